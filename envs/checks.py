"""The argument checks shared by the environments: one meaning of "an integer", "a number" and
"an array of numbers", so that numpy scalars pass wherever Python numbers do and booleans,
strings, complex numbers and ``None`` never pass as numbers.
"""

from __future__ import annotations

import numbers

import numpy as np

# The numpy dtype kinds that hold real numbers: signed and unsigned integers and floats (not
# bool 'b', complex 'c', strings 'U'/'S', objects 'O', dates 'M'/'m').
REAL_KINDS = "iuf"


def is_integer(value: object) -> bool:
    """A Python or numpy integer (``np.int64`` ...), not a ``bool``."""
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def is_real(value: object) -> bool:
    """A Python or numpy real number (``int``, ``float``, ``np.float32`` ...), not a ``bool``."""
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def integer(name: str, value: object, minimum: int, maximum: int | None = None, why: str = "") -> int:
    """``value`` as a Python ``int`` in ``[minimum, maximum]``, or ``ValueError`` naming it (and,
    past ``maximum``, the cap and ``why`` it is there)."""
    if not is_integer(value) or value < minimum:  # type: ignore[operator]
        raise ValueError(f"{name} = {value!r} must be an integer >= {minimum}")
    if maximum is not None and value > maximum:  # type: ignore[operator]
        reason = f" ({why})" if why else ""
        raise ValueError(f"{name} = {value!r} is more than the cap of {maximum:,}{reason}")
    return int(value)  # type: ignore[call-overload]


def real_array(value: object) -> np.ndarray | None:
    """``value`` as a numpy array of real numbers (integers or floats), or ``None`` if it is not
    one (``None``, a string, booleans, complex numbers, objects, a ragged list)."""
    if value is None or isinstance(value, (str, bytes)):
        return None
    try:
        array = np.asarray(value)
    except (TypeError, ValueError):
        return None
    return array if array.dtype.kind in REAL_KINDS else None


def action(value: object, shape: tuple[int, ...]) -> np.ndarray:
    """An action as an array of real numbers of exactly ``shape``, or ``ValueError`` saying what
    was given (no broadcasting: ``[0.5]`` for a three-joint arm is refused, not applied to
    every joint)."""
    array = real_array(value)
    if array is None or array.shape != shape:
        raise ValueError(
            f"action {value!r} must be {shape} numbers in [-1, 1] (a real array of exactly shape"
            f" {shape}); got {given(value)}"
        )
    return array


def given(value: object) -> str:
    """What ``value`` is, for a message: its type, and for arrays and lists its dtype and shape."""
    if value is None:
        return "None"
    if isinstance(value, np.ndarray):
        return f"an array of dtype {value.dtype} and shape {value.shape}"
    if isinstance(value, (list, tuple)):
        array = real_array(value)
        shape = f" of shape {array.shape}" if array is not None else " (not all real numbers)"
        return f"a {type(value).__name__}{shape}"
    return f"a {type(value).__name__}"


def seed(value: object, name: str = "seed") -> int | None:
    """A reset seed: ``None`` or a Python or numpy integer >= 0, as ``int``; else ``ValueError``."""
    if value is None:
        return None
    if not is_integer(value) or value < 0:  # type: ignore[operator]
        raise ValueError(f"{name} = {value!r} must be None or an integer >= 0")
    return int(value)  # type: ignore[call-overload]
