"""Where the sweeps (``experiment``, ``census``) run their tasks: in this process, on a local Dask
cluster of worker processes, or on an existing Dask cluster given by its scheduler's address.

Every task is a plain function of picklable arguments (text, numbers) that returns plain data, so
that any of the three gives the same numbers; the caller records each answer as it arrives.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from typing import Any

from ..core.signals import deferred

#: How long to wait for an existing Dask scheduler to answer (s).
SCHEDULER_TIMEOUT_S = 10.0


@contextlib.contextmanager
def dask_client(workers: int | None, scheduler: str | None) -> Iterator[Any]:
    """A ``dask.distributed.Client``: of a new local cluster of ``workers`` single-threaded worker
    processes on the loopback address, or of the scheduler at ``scheduler`` (``tcp://host:port``).

    Raises a RuntimeError that names the problem when Dask is missing or no scheduler answers.
    """
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise RuntimeError("Dask is not installed: pip install 'minlp-track[dist]'") from None
    cluster = client = None
    try:
        if scheduler is None:
            # the workers ignore Ctrl-C (dask_setup: this process stops the sweep and closes them),
            # and a stop signal waits until the cluster exists, so that the finally below closes it
            with deferred():
                cluster = LocalCluster(n_workers=workers or 1, threads_per_worker=1, processes=True,
                                       host="127.0.0.1", dashboard_address=None, preload=[__name__])
            client = Client(cluster)
        else:
            check_scheduler(scheduler)
            try:
                client = Client(scheduler, timeout=SCHEDULER_TIMEOUT_S)
            except (OSError, TimeoutError, ValueError) as exc:
                raise RuntimeError(f"--scheduler {scheduler}: no Dask scheduler answered within "
                                   f"{SCHEDULER_TIMEOUT_S:g} s ({exc})") from None
        yield client
    except KeyboardInterrupt:  # the sweep stops: the cluster's own account of its shutdown is noise
        _quiet(client)
        raise
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()


def check_scheduler(address: str, timeout_s: float | None = None) -> None:
    """Raise a RuntimeError naming ``address`` unless a Dask scheduler there completes Dask's
    handshake within ``timeout_s`` (default :data:`SCHEDULER_TIMEOUT_S`).

    ``Client(address, timeout=...)`` does not bound the handshake: a server that accepts the
    connection and never answers (any non-Dask TCP service) held it for ever. Here the whole
    connection, handshake included, runs under one deadline in an event loop of its own.
    """
    import asyncio

    from distributed.comm import connect

    limit_s = SCHEDULER_TIMEOUT_S if timeout_s is None else timeout_s

    async def probe() -> None:
        comm = await asyncio.wait_for(connect(address, timeout=limit_s), limit_s)
        await comm.close()

    why = f"--scheduler {address}: no Dask scheduler answered within {limit_s:g} s"
    try:
        asyncio.run(probe())
    except TimeoutError:
        raise RuntimeError(why) from None
    except Exception as exc:  # a refused connection, a bad address, a server speaking another protocol
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise RuntimeError(f"{why} ({first})") from None


def dask_setup(worker: Any) -> None:
    """Run by each worker of :func:`dask_client`'s local cluster as it starts (Dask's preload):
    Ctrl-C, which a terminal sends to the whole process group, is the command's to handle (it
    saves what finished and closes the cluster): the worker ignores it instead of printing a
    traceback and failing its task."""
    import signal

    with contextlib.suppress(ValueError):  # (only the main thread sets handlers)
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def _quiet_logs() -> None:
    import logging

    logging.getLogger("distributed").setLevel(logging.CRITICAL)


def _quiet(client: Any) -> None:
    """Silence Dask's logs here and on the workers: after an interrupt its warnings about the
    cancelled tasks and the closing workers say nothing the user needs (the command says one line)."""
    _quiet_logs()
    if client is None:
        return
    with contextlib.suppress(Exception):  # a worker that cannot be reached keeps its logs
        client.run(_quiet_logs, on_error="ignore")
