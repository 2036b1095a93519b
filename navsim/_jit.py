"""The JIT compile clock, and numba's on-disk caches kept true to the sources.

**Compile clock.** Seconds this process spent compiling numba code.

A wall-time limit is a guard against hung controllers, not against a first run: the numba
kernels of navsim and of the controllers compile on first use (or load from their on-disk
cache), which on a fresh or busy machine can take longer than an episode's limit. The
episode loop (:func:`navsim.episode.run.run_episode`) and the harness's watchdog
(``benchmarks.watchdog``) therefore leave the time spent compiling out of the limit: they
read :func:`compile_seconds` when the plain wall clock says the limit has passed, and only
then.

The clock listens to numba's ``numba:compile`` event (``numba.core.event``), counting the
outermost compilation only (a compilation that compiles others is counted once, as numba's
``TimingListener`` does), including the one running now. It is installed on first use;
without numba it reads 0.

**Fresh caches.** numba's ``cache=True`` checks only the stamp of the file that defines a
cached function; the machine code it stores also holds every kernel it calls and every
constant it imports, from other files. After a change there (an edit, a ``git pull``) the
caller's cache would run the old code. :func:`fresh_caches` (called by every kernel module
when imported) stamps a package's kernel modules and the modules they import, and deletes
that package's numba cache files (``__pycache__/*.nbi``, ``*.nbc``) when the stamp changed.

>>> before = compile_seconds()
>>> compile_seconds() >= before >= 0.0
True
"""

from __future__ import annotations

import hashlib
import re
import sys
import threading
import time
from pathlib import Path
from typing import Any

_LOCK = threading.Lock()
_STATE = {"done": 0.0, "depth": 0, "since": 0.0}  # seconds done, open depth, open since
_INSTALLED: list[Any] = []  # the listener, once registered (or None without numba)


def _install() -> None:
    """Register the listener with numba's event system (once per process)."""
    with _LOCK:
        if _INSTALLED:
            return
        try:  # numba is a dependency; a process without it has nothing to count
            from numba.core import event
        except ImportError:  # pragma: no cover - numba is always installed with navsim
            _INSTALLED.append(None)
            return

        class _Clock(event.Listener):  # type: ignore[misc]
            def on_start(self, ev: Any) -> None:
                with _LOCK:
                    if _STATE["depth"] == 0:
                        _STATE["since"] = time.perf_counter()
                    _STATE["depth"] += 1

            def on_end(self, ev: Any) -> None:
                with _LOCK:
                    _STATE["depth"] -= 1
                    if _STATE["depth"] == 0:
                        _STATE["done"] += time.perf_counter() - _STATE["since"]

        listener = _Clock()
        event.register("numba:compile", listener)
        _INSTALLED.append(listener)


def compile_seconds() -> float:
    """Seconds [s] this process has spent compiling numba code, the compilation now included."""
    if not _INSTALLED:
        _install()
    with _LOCK:
        open_for = time.perf_counter() - _STATE["since"] if _STATE["depth"] else 0.0
        return _STATE["done"] + open_for


def compiling() -> bool:
    """True while a numba compilation is running (in any thread)."""
    if not _INSTALLED:
        _install()
    with _LOCK:
        return _STATE["depth"] > 0


_IMPORT = r"^[ \t]*(?:from[ \t]+((?:{p})[\w.]*)[ \t]+import[ \t]+(?:\(([^)]*)\)|([\w \t,]*))|import[ \t]+((?:{p})[\w.]*))"  # fmt: skip
_FRESH: set[str] = set()  # packages checked in this process
STAMP = "numba-sources.stamp"  # in the package's __pycache__


def _module_file(name: str) -> Path | None:
    """The source file of module ``name`` of an imported package, found without importing it."""
    top, *rest = name.split(".")
    root = sys.modules.get(top)
    if root is None or getattr(root, "__file__", None) is None:
        return None
    base = Path(root.__file__).parent.joinpath(*rest)  # type: ignore[arg-type]
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def kernel_sources(package: str) -> list[Path]:
    """The package's kernel modules (``*kernel*.py``) and, transitively, what they import."""
    root = Path(sys.modules[package].__file__).parent  # type: ignore[arg-type]
    todo = sorted(root.rglob("*kernel*.py"))
    imports = re.compile(
        _IMPORT.format(p="|".join(sorted({"navsim", "controllers", package}))), re.M
    )
    seen: set[Path] = set()
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        for source, grouped, names, plain in imports.findall(f.read_text(encoding="utf-8")):
            modules = [source or plain]  # and "from navsim import _pymunk": a module too
            listed = (grouped or names).split(",")
            modules += [f"{source}.{n.split()[0]}" for n in listed if source and n.strip()]
            for dep in filter(None, map(_module_file, modules)):
                if dep not in seen:
                    todo.append(dep)
    return sorted(seen)


def fresh_caches(package: str) -> None:
    """Delete ``package``'s numba cache files if its kernels' sources changed (once per process).

    The stamp is the path, modification time and size of every file of
    :func:`kernel_sources`; a read-only package (nothing to delete or stamp) is left alone.
    """
    if package in _FRESH:
        return
    _FRESH.add(package)
    try:
        files = kernel_sources(package)
        stamp = hashlib.sha256()
        for f in files:
            st = f.stat()
            stamp.update(f"{f}|{st.st_mtime_ns}|{st.st_size}\n".encode())
        digest = stamp.hexdigest()
        root = Path(sys.modules[package].__file__).parent  # type: ignore[arg-type]
        cache = root / "__pycache__" / STAMP
        if cache.is_file() and cache.read_text(encoding="utf-8") == digest:
            return
        for old in [*root.rglob("__pycache__/*.nbi"), *root.rglob("__pycache__/*.nbc")]:
            old.unlink(missing_ok=True)
        cache.parent.mkdir(exist_ok=True)
        cache.write_text(digest, encoding="utf-8")
    except OSError:  # a read-only installation: numba itself caches elsewhere or not at all
        return
