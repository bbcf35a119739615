"""Compiled kernels made for one plant, loaded from numba's on-disk cache in a new process.

A kernel that calls a plant's ``derivative`` (the simulator's step with RK4 inside it, a
controller's linearisation) is written once, as a plain module-level function that calls the
derivative, or a kernel made for it, by a global name; :func:`plant_kernel` compiles a copy of it
with that name bound to one plant's function. numba's cache cannot find the two obvious ways of
doing this again in a new process (numba 0.68, measured): a closure made in a factory is keyed by
a pickle of its cells, in which a dispatcher carries a fresh uuid, and a dispatcher passed as an
argument is typed with its address. Both compile again in every process, and both add a cache
file each time. A copy of a module-level function with other globals is found again: numba keys
it by its file, its qualified name and its bytecode. The copy's qualified name names what it is
bound to and carries a digest of the other files its code comes from and of the numbers it reads
from globals, so

- two plants never share an entry (the two Pendubots' kernels have the same signature, and the
  bytecode is the template's in both), and
- editing a plant (or the integrator) gives a new entry instead of the old machine code: numba
  checks the stamp of the template's file only, not of the files of the functions it calls. The
  old entries stay in ``__pycache__`` (about 100 kB a plant), found again if the file goes back.

The cache lives in the ``__pycache__`` beside the template (numba's default); where that is not
writable numba uses its user-wide cache directory, and where neither is, the kernel is compiled
in every process, as it is where what it is bound to has no name that a new process would find
again (a function made in a factory around something other than such functions and numbers).
"""

from __future__ import annotations

import hashlib
import inspect
import os
import sys
import types
from collections.abc import Callable, Iterator, Mapping
from typing import Any

from numba import njit
from numba.core.dispatcher import Dispatcher


def unbound(name: str) -> Callable[..., None]:
    """The module-level placeholder for a template's global ``name``, which :func:`plant_kernel`
    binds per plant (linters and readers then see what the template calls)."""

    def placeholder(*args: object) -> None:
        raise TypeError(f"{name} is bound per plant by plant_kernel: call the kernel it returns")

    placeholder.__name__ = placeholder.__qualname__ = name
    return placeholder


def plant_kernel(template: Callable, bindings: Mapping[str, object], **options: Any) -> Callable:
    """``template`` (a module-level function, not compiled) compiled by ``njit(**options)`` with
    its global names ``bindings`` bound to the given objects, cached on disk (module docstring).

    The copy shares the template's code and sees its module's globals as they are now, with the
    bindings in their place."""
    if template.__closure__ is not None:
        raise ValueError(f"{template.__qualname__}: a template is a module-level function, not a closure")
    namespace = dict(template.__globals__)
    namespace.update(bindings)
    function = types.FunctionType(template.__code__, namespace, template.__name__, template.__defaults__)
    tag = _cache_tag(function, bindings)
    if tag is None:
        return njit(**options)(function)
    function.__qualname__ = f"{template.__qualname__}.<{tag}>"
    try:
        return njit(cache=True, **options)(function)
    except RuntimeError:  # numba finds no writable cache directory: compile in every process
        return njit(**options)(function)


def _cache_tag(function: types.FunctionType, bindings: Mapping[str, object]) -> str | None:
    """``label.digest`` for the cache name of ``function`` compiled with ``bindings``: the modules
    of the module-level functions bound (e.g. ``dr106``), and a digest of the bindings, of the
    files the compiled code comes from (the template's own excepted: numba checks that one) and of
    the numbers it reads from globals (numba freezes them into the machine code). ``None`` where a
    binding has no name that a new process finds again, or a file cannot be read."""
    labels: list[str] = []
    identities = []
    for name in sorted(bindings):
        identity = _identity(bindings[name], labels)
        if identity is None:
            return None
        identities.append(f"{name}={identity}")
    files, constants = _dependencies(function)
    digest = hashlib.sha256("\n".join(identities + sorted(constants)).encode())
    for path in sorted(files - {inspect.getfile(function)}):
        try:
            with open(path, "rb") as file:
                content = file.read()
        except OSError:
            return None
        digest.update(f"\n{os.path.basename(path)}:".encode() + hashlib.sha256(content).digest())
    label = "-".join(dict.fromkeys(labels)) or "bound"
    return f"{label}.{digest.hexdigest()[:16]}"


def _identity(value: object, labels: list[str]) -> str | None:
    """What ``value`` is, as a new process would name it: a module-level dispatcher by its module
    and qualified name (its module's last part appended to ``labels``), a dispatcher made in a
    factory by its qualified name, line and the identities of its cells, a constant by its
    ``repr``; ``None`` for anything else."""
    if isinstance(value, Dispatcher):
        func = value.py_func
        name = f"{func.__module__}.{func.__qualname__}"
        if func.__closure__ is None:
            if _lookup(func.__module__, func.__qualname__) is not value:
                return None
            labels.append(func.__module__.rpartition(".")[2])
            return name
        cells = [_identity(cell.cell_contents, labels) for cell in func.__closure__]
        if any(cell is None for cell in cells):
            return None
        return f"{name}:{func.__code__.co_firstlineno}({', '.join(map(str, cells))})"
    return repr(value) if _is_constant(value) else None


def _is_constant(value: object) -> bool:
    if isinstance(value, tuple):
        return all(_is_constant(item) for item in value)
    return value is None or isinstance(value, (bool, int, float, complex, str))


def _lookup(module: str, qualname: str) -> object:
    """The object at ``qualname`` in the imported ``module`` (``None`` if there is none)."""
    value: object = sys.modules.get(module)
    for part in qualname.split("."):
        value = vars(value).get(part) if hasattr(value, "__dict__") else None
    return value


def _dependencies(function: types.FunctionType) -> tuple[set[str], set[str]]:
    """The files of ``function`` and of every dispatcher its code reaches, transitively, and the
    constants they read, as ``module:name=repr``. Reached: what the code names among its globals,
    the attributes of the global modules it names, its closure cells (overloads registered with
    ``numba.extending`` are not followed)."""
    files: set[str] = set()
    constants: set[str] = set()
    seen: set[int] = set()
    stack = [function]
    while stack:
        func = stack.pop()
        if id(func) in seen:
            continue
        seen.add(id(func))
        files.add(inspect.getfile(func))
        for name, value in _referenced(func):
            if isinstance(value, Dispatcher):
                stack.append(value.py_func)
            elif _is_constant(value):
                constants.add(f"{func.__module__}:{name}={value!r}")
    return files, constants


def _referenced(func: types.FunctionType) -> Iterator[tuple[str, object]]:
    """What ``func``'s code may name: its globals, their members where they are modules, its
    closure cells (over-counted: an attribute name is looked up as a global too)."""
    names = set(_names(func.__code__))
    namespace = func.__globals__
    for name in sorted(names & namespace.keys()):
        value = namespace[name]
        yield name, value
        if isinstance(value, types.ModuleType):
            members = vars(value)
            for attribute in sorted(names & members.keys()):
                yield f"{name}.{attribute}", members[attribute]
    yield from zip(func.__code__.co_freevars, (cell.cell_contents for cell in func.__closure__ or ()))


def _names(code: types.CodeType) -> Iterator[str]:
    """The global and attribute names ``code`` and the code nested in it use."""
    yield from code.co_names
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            yield from _names(const)
