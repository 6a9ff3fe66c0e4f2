"""Compiled C code of an NLP's functions, cached on disk.

CasADi generates C for the functions IPOPT calls (objective, constraints, their gradient
and Jacobian, the Hessian of the Lagrangian); gcc turns it into a shared library that
``casadi.nlpsol`` loads. Compiling takes tens of seconds, so each library is built once
per machine and reused: its file name is the SHA-256 of the generated source and the
compiler command, which changes whenever the problem's shape, its constants, the model
code or CasADi's code generator do. Nothing is ever written inside the package.

Cache location, first that applies: ``$EDT_GYM_CACHE_DIR/casadi``,
``$XDG_CACHE_HOME/edt_gym/casadi``, ``~/.cache/edt_gym/casadi``; if that cannot be
written, a directory of this user's under the system's temporary directory. Several
processes (e.g. Ray workers) may ask for the same library at once: one compiles under a
file lock, the others wait and load its result.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import logging
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

log = logging.getLogger(__name__)

CACHE_ENV = "EDT_GYM_CACHE_DIR"
# -O2: the NLP's functions 20 % faster than at -O1 (0.69 against 0.86 ms a solve) for a
# compile of about 40 s instead of 20, once per machine. No -march=native and no
# -ffast-math: either could change the floating-point results.
DEFAULT_FLAGS = ("-O2",)
SOURCE_NAME = "edt_ocp"  # fixed, so that the generated text (and its hash) is reproducible


class CompileError(RuntimeError):
    """The C compiler is missing or failed."""


def cache_dir() -> Path:
    """The directory compiled libraries are kept in (created if needed)."""
    if os.environ.get(CACHE_ENV):
        base = Path(os.environ[CACHE_ENV])
    elif os.environ.get("XDG_CACHE_HOME"):
        base = Path(os.environ["XDG_CACHE_HOME"]) / "edt_gym"
    else:
        base = Path.home() / ".cache" / "edt_gym"
    for candidate in (base / "casadi",
                      Path(tempfile.gettempdir()) / f"edt_gym-{os.getuid()}" / "casadi"):
        try:
            candidate.mkdir(parents=True, exist_ok=True)
            probe = tempfile.NamedTemporaryFile(dir=candidate, prefix=".probe", delete=True)
            probe.close()
            return candidate
        except OSError:
            log.info("compiled-code cache %s is not writable; trying the next place", candidate)
    raise CompileError("no writable directory for the compiled-code cache; set "
                       f"{CACHE_ENV} to one")


def compiler() -> str:
    """The C compiler: $CC, else gcc, else cc."""
    cc = os.environ.get("CC") or shutil.which("gcc") or shutil.which("cc")
    if not cc:
        raise CompileError("no C compiler found (gcc or cc, or set CC)")
    return cc


@contextlib.contextmanager
def _locked(path: Path):
    with open(path, "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


NLP_FUNCTIONS = ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l", "nlp_grad")


def compiled_library(solver, flags=DEFAULT_FLAGS) -> Path:
    """The shared library of an nlpsol's generated code (its oracle and every derivative
    IPOPT uses), compiled on first use; ``casadi.nlpsol(name, "ipopt", str(path), opts)``
    loads it.

    Raises :class:`CompileError` when no compiler is found or compilation fails.
    """
    import casadi as ca

    cc = compiler()
    with tempfile.TemporaryDirectory(prefix="edt_ocp_") as work:
        gen = ca.CodeGenerator(f"{SOURCE_NAME}.c")
        gen.add(solver.oracle())
        for name in NLP_FUNCTIONS:
            if solver.has_function(name):
                gen.add(solver.get_function(name))
        source = Path(gen.generate(work + os.sep))
        text = source.read_bytes()
        command = [Path(cc).name, *flags, "-shared", "-fPIC"]
        key = hashlib.sha256(text + repr(command).encode()).hexdigest()[:24]
        directory = cache_dir()
        target = directory / f"{SOURCE_NAME}_{key}.so"
        if target.exists():
            return target
        with _locked(directory / f"{SOURCE_NAME}_{key}.lock"):
            if target.exists():  # another process compiled it while this one waited
                return target
            partial = Path(work) / "out.so"
            log.info("compiling the OCP's C code (%d kB) with %s %s; once per machine",
                     len(text) // 1024, cc, " ".join(flags))
            try:
                subprocess.run([cc, *flags, "-shared", "-fPIC", "-o", str(partial),
                                str(source), "-lm"], check=True, capture_output=True)
            except (OSError, subprocess.CalledProcessError) as exc:
                detail = getattr(exc, "stderr", b"") or b""
                raise CompileError(f"compiling the OCP failed: {exc}; "
                                   f"{detail.decode(errors='replace')[-2000:]}") from exc
            staged = directory / f".{target.name}.{os.getpid()}"
            shutil.copyfile(partial, staged)
            os.replace(staged, target)  # atomic: readers never see half a library
        return target
