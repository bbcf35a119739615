"""A PD controller of my own for the horizontal pendulum, tuned and ranked by fuzzygym."""

import numpy as np

from fuzzygym.controllers import Controller, Parameter


class MyPD(Controller):
    """``tau = -kp (q - q_ref) - kd (q' - q_ref')``, clipped to the task's torque limit."""

    name = "my-pd"
    supported_tasks = ("hpend-step",)

    @classmethod
    def parameter_space(cls, task):
        return (
            Parameter("kp", 2.0, 0.1, 50.0, "stiffness (torque unit per rad)", log=True),
            Parameter("kd", 0.5, 0.01, 10.0, "damping (torque unit per rad/s)", log=True),
        )

    def act(self, observation):
        position, velocity, reference, reference_velocity = self.split(observation)
        torque = -self.params["kp"] * (position - reference) - self.params["kd"] * (
            velocity - reference_velocity
        )
        limit = np.asarray(self.task.torque_limit)
        return np.clip(torque, -limit, limit)
