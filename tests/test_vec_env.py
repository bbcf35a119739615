"""The batched SB3 VecEnv equals SB3's DummyVecEnv of the single environments step for step."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import torch
from stable_baselines3 import A2C, PPO
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from fuzzygym.baselines.features import ActionRepeat, PolicyFeatures
from fuzzygym.baselines.train import make_vec_env
from fuzzygym.baselines.vec_env import BatchedVecEnv
from fuzzygym.envs import get_task
from fuzzygym.envs.env import FuzzyGymEnv

torch.set_num_threads(1)

KEYWORDS = ("is_success",)


def dummy(task: str, n: int, features: str, frame_skip: int, **overrides) -> DummyVecEnv:
    """The reference: DummyVecEnv of ``gym.make`` single environments wrapped as training does."""

    def make() -> gym.Env:
        env: gym.Env = PolicyFeatures(gym.make(get_task(task).env_id, **overrides), features)
        env = ActionRepeat(env, frame_skip) if frame_skip > 1 else env
        return Monitor(env, info_keywords=KEYWORDS)

    return DummyVecEnv([make for _ in range(n)])


def batched(task: str, n: int, features: str, frame_skip: int, **overrides) -> BatchedVecEnv:
    return BatchedVecEnv(task, n, features, frame_skip, monitor=True, info_keywords=KEYWORDS, **overrides)


def same(a: object, b: object) -> bool:
    """Equal to the last bit, and of the same type (arrays: same dtype, shape and memory order,
    which decides how numpy sums them, e.g. in VecNormalize's running mean)."""
    if isinstance(a, np.ndarray):
        return (
            isinstance(b, np.ndarray)
            and a.dtype == b.dtype
            and a.flags.c_contiguous == b.flags.c_contiguous
            and np.array_equal(a, b)
        )
    return type(a) is type(b) and a == b


def assert_same_infos(expected: list[dict], got: list[dict]) -> None:
    assert len(expected) == len(got)
    for i, (a, b) in enumerate(zip(expected, got)):
        assert list(a) == list(b), f"copy {i}: keys {list(a)} != {list(b)}"
        for key in a:
            if key == "episode":  # Monitor's record; its "t" is wall time
                ea = {k: v for k, v in a[key].items() if k != "t"}
                eb = {k: v for k, v in b[key].items() if k != "t"}
                assert list(ea) == list(eb) and all(same(ea[k], eb[k]) for k in ea), (i, ea, eb)
            else:
                assert same(a[key], b[key]), (i, key, a[key], b[key])


def torque_limit(task: str, factor: float) -> tuple[float, ...]:
    return tuple(factor * t for t in get_task(task).torque_limit)


# (task, features, frame_skip, overrides, some episodes terminate): short horizons cross many
# episode ends; without their regions, the larger torque limits make some episodes diverge
# (terminated) and others reach the horizon (truncated); with its region, the Pendubot falls
# out of it (terminated).
NO_REGION = {"termination_error": None}
CASES = [
    pytest.param(
        "pendubot-balance",
        "trig",
        3,
        {"horizon": 0.5, "torque_limit": torque_limit("pendubot-balance", 4), **NO_REGION},
        True,
        id="pendubot-balance-trig-skip3",
    ),
    pytest.param(
        "hpend-step",
        "raw",
        1,
        {"horizon": 0.5, "torque_limit": torque_limit("hpend-step", 10), **NO_REGION},
        True,
        id="hpend-step",
    ),
    pytest.param(
        "pendubot-track", "trig", 2, {"horizon": 0.5, **NO_REGION}, False, id="pendubot-track-trig-skip2"
    ),
    pytest.param("dr106-step", "raw", 1, {"horizon": 0.5}, False, id="dr106-step-3-actuators"),
    pytest.param("pendubot-balance", "raw", 1, {"horizon": 0.15}, True, id="pendubot-balance-region"),
]


@pytest.mark.parametrize(("task", "features", "frame_skip", "overrides", "terminating"), CASES)
def test_the_batched_vec_env_equals_dummy_vec_env_step_for_step(
    task, features, frame_skip, overrides, terminating
):
    n = 5
    reference, ours = (
        dummy(task, n, features, frame_skip, **overrides),
        batched(task, n, features, frame_skip, **overrides),
    )
    assert ours.observation_space == reference.observation_space
    assert ours.action_space == reference.action_space
    reference.seed(7), ours.seed(7)
    assert same(reference.reset(), ours.reset())
    assert_same_infos(reference.reset_infos, ours.reset_infos)
    rng = np.random.default_rng(0)
    shape = (n, *reference.action_space.shape)
    ends = {"terminated": 0, "truncated": 0}
    for k in range(240):
        actions = rng.uniform(-1.5, 1.5, shape).astype(np.float32)  # beyond [-1, 1]: clipped
        expected, got = reference.step(actions), ours.step(actions)
        for a, b in zip(expected[:3], got[:3]):  # observations, rewards, dones
            assert same(a, b), (k, a, b)
        assert_same_infos(expected[3], got[3])
        assert_same_infos(reference.reset_infos, ours.reset_infos)
        for info in expected[3]:
            if "terminal_observation" in info:
                ends["truncated" if info["TimeLimit.truncated"] else "terminated"] += 1
        if k == 80:  # a reset mid-episode with new seeds
            reference.seed(123), ours.seed(123)
            assert same(reference.reset(), ours.reset())
        if k == 160:  # an unseeded reset goes on with each copy's generator; options set a state
            options = [{}] * n
            options[1] = {"state": get_task(task).initial_state}
            reference.set_options(options), ours.set_options(options)
            assert same(reference.reset(), ours.reset())
            assert_same_infos(reference.reset_infos, ours.reset_infos)
    assert ends["truncated"] >= 2 * n, ends
    if terminating:
        assert ends["terminated"] >= n, ends


def test_seeds_are_per_copy_like_single_environments_seeded_s_plus_i():
    ours = batched("pendubot-swingup", 3, "raw", 1)
    ours.seed(40)
    first = ours.reset()
    for i in range(3):
        env = gym.make("fuzzygym/PendubotSwingup-v1")
        obs, _ = env.reset(seed=40 + i)
        assert same(obs, first[i])


@pytest.mark.slow
def test_ppo_learns_on_it_the_same_run_as_on_dummy_vec_env_through_make_vec_env():
    """SB3 accepts it (PPO and A2C learn on it, under VecNormalize), and the training is the same
    run as on DummyVecEnv: the same seeds give the same parameters to the last bit."""
    params = []
    for use_batched in (False, True, True):
        venv = make_vec_env("pendubot-balance", "trig", 4, 8, 3, {}, batched=use_batched)
        assert isinstance(venv, VecNormalize)
        assert isinstance(venv.venv, BatchedVecEnv) is use_batched
        model = PPO("MlpPolicy", venv, seed=3, device="cpu", n_steps=128, batch_size=256, n_epochs=2)
        model.learn(2048)
        params.append([p.detach().clone() for p in model.policy.parameters()])
    for other in params[1:]:
        assert all(torch.equal(a, b) for a, b in zip(params[0], other))
    a2c = A2C("MlpPolicy", make_vec_env("dr106-step", "raw", 1, 4, 0, {}, batched=True), seed=0, device="cpu")
    a2c.learn(400)


def test_make_vec_env_keeps_dummy_vec_env_unless_asked():
    assert isinstance(make_vec_env("pendubot-balance", "trig", 4, 2, 0, None), DummyVecEnv)
    venv = make_vec_env("pendubot-balance", "trig", 4, 2, 0, None, batched=True)
    assert isinstance(venv, BatchedVecEnv)
    assert venv.env_is_wrapped(Monitor) == [True, True]
    assert venv.env_is_wrapped(ActionRepeat) == [True, True]
    assert venv.env_is_wrapped(gym.ObservationWrapper) == [True, True]
    assert batched("hpend-step", 2, "raw", 1).env_is_wrapped(ActionRepeat, indices=[1]) == [False]


def test_attributes_methods_and_images():
    ours = BatchedVecEnv("hpend-step", 3, "raw", 2, render_mode="rgb_array")
    assert ours.get_attr("frame_skip") == [2, 2, 2]
    assert ours.get_attr("task", indices=[0])[0].name == "hpend-step"
    assert ours.get_attr("observation_space", 1) == [ours.observation_space]
    assert ours.has_attr("render_mode") and not ours.has_attr("no_such_thing")
    with pytest.raises(AttributeError, match="no_such_thing"):
        ours.get_attr("no_such_thing")
    with pytest.raises(IndexError):
        ours.get_attr("task", indices=[3])
    ours.set_attr("marker", 5)
    assert ours.get_attr("marker") == [5, 5, 5]
    with pytest.raises(ValueError, match="all 3"):
        ours.set_attr("marker", 6, indices=[0])
    with pytest.raises(AttributeError, match="reset"):
        ours.env_method("reset")
    ours.seed(0)
    ours.reset()
    images = ours.get_images()
    assert len(images) == 3 and all(image.shape == (400, 400, 3) for image in images)
    assert ours.env_method("render", indices=[2])[0].shape == (400, 400, 3)
    assert ours.render().ndim == 3  # SB3 tiles the copies into one image


def test_bad_actions_are_refused_before_anything_changes():
    ours = batched("pendubot-balance", 2, "trig", 3)
    ours.seed(0)
    ours.reset()
    before = ours.sim.state.copy()
    for bad in (np.zeros(2), np.zeros((3, 1)), [[np.nan], [0.0]], [["a"], ["b"]]):
        with pytest.raises(ValueError):
            ours.step(bad)
    assert np.array_equal(ours.sim.state, before)
    obs, rewards, _dones, _infos = ours.step([[0.5], [-0.5]])  # nested lists are checked and read
    assert obs.shape == (2, ours.observation_space.shape[0]) and rewards.dtype == np.float32


def test_the_rl_observation_is_refused_rather_than_served_wrong():
    with pytest.raises(ValueError, match="observation = 'rl': BatchedVecEnv serves the state observation"):
        BatchedVecEnv("pendubot-balance", 2, observation="rl")


def _episodes_of(venv: BatchedVecEnv, steps: int, seed: int):
    """Run ``venv`` under random actions; per copy, its finished episodes as (world, seed,
    actions, observations, rewards, terminal) with the observations from the reset's on."""
    rng = np.random.default_rng(seed)
    n = venv.num_envs
    obs = venv.reset()
    running = [
        {
            "world": venv.episode_worlds[i],
            "seed": int(venv.episode_seeds[i]),
            "obs": [obs[i]],
            "act": [],
            "rew": [],
        }
        for i in range(n)
    ]
    finished: list[list[dict]] = [[] for _ in range(n)]
    for _ in range(steps):
        actions = rng.uniform(-1, 1, (n, venv.action_space.shape[0])).astype(np.float32)
        obs, rewards, dones, infos = venv.step(actions)
        for i in range(n):
            episode = running[i]
            episode["act"].append(actions[i])
            episode["rew"].append(rewards[i])
            if dones[i]:
                episode["obs"].append(infos[i]["terminal_observation"])
                episode["truncated"] = infos[i]["TimeLimit.truncated"]
                finished[i].append(episode)
                running[i] = {
                    "world": venv.episode_worlds[i],
                    "seed": int(venv.episode_seeds[i]),
                    "obs": [obs[i]],
                    "act": [],
                    "rew": [],
                }
            else:
                episode["obs"].append(obs[i])
    return finished


def test_domain_randomised_copies_run_each_episode_as_its_worlds_single_environment():
    """Each copy draws a world of its kind and a seed at every reset; each finished episode is,
    to the bit, that world's single environment (perturbation.make_env) reset with that seed
    and given the same actions, though the copies restart at different steps."""
    from fuzzygym.evaluation.robustness import DRAWN_CATEGORIES, drawn_suite

    spec = get_task("pendubot-balance").replace(horizon=0.4)
    pool = drawn_suite(spec, 64, seed=1)
    worlds = [[None]] + [[w for w in pool if w.category == c] for c in DRAWN_CATEGORIES]
    venv = BatchedVecEnv(spec, len(worlds), "trig", 4, worlds=worlds)
    venv.seed(5)
    finished = _episodes_of(venv, 120, seed=2)
    lengths = set()
    for i, episodes in enumerate(finished):
        assert len(episodes) >= 3, f"copy {i} finished {len(episodes)} episodes"
        drawn = {id(e["world"]) for e in episodes}
        assert i == 0 or len(drawn) > 1, f"copy {i} kept one world"
        for k, episode in enumerate(episodes):
            world = episode["world"]
            env = FuzzyGymEnv(spec) if world is None else world.make_env(spec)
            single = ActionRepeat(PolicyFeatures(env, "trig"), 4)
            obs, _ = single.reset(seed=episode["seed"])
            what = f"copy {i} episode {k} in {'nominal' if world is None else world.name}"
            assert np.array_equal(obs, episode["obs"][0]), what
            for t, action in enumerate(episode["act"]):
                obs, reward, terminated, truncated, _ = single.step(action)
                assert np.array_equal(obs, episode["obs"][t + 1]), f"{what}, decision {t}"
                assert np.float32(reward) == episode["rew"][t], f"{what}, decision {t}"
            assert terminated or truncated, what
            assert truncated == episode["truncated"], what
            lengths.add(len(episode["act"]))
    assert len(lengths) > 3  # the copies restarted at many different steps


def test_domain_randomised_worlds_are_checked():
    from fuzzygym.evaluation.robustness import suite

    spec = get_task("pendubot-balance")
    entries = {p.category: p for p in suite(spec)}
    with pytest.raises(ValueError, match="copy 1 has no worlds"):
        BatchedVecEnv(spec, 2, worlds=[[None], []])
    with pytest.raises(ValueError, match="different wrappers"):
        BatchedVecEnv(spec, 2, worlds=[[None], [entries["delay"], entries["noise"]]])
    with pytest.raises(ValueError, match="another engine"):
        BatchedVecEnv(spec, 1, worlds=[[entries["engine"]]])
    with pytest.raises(ValueError, match="each of the 2 copies"):
        BatchedVecEnv(spec, 2, worlds=[[None]])
