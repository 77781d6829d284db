"""Where the sweeps (``experiment``, ``census``) run their tasks: in this process, on a local Dask
cluster of worker processes, or on an existing Dask cluster given by its scheduler's address.

Every task is a plain function of picklable arguments (text, numbers) that returns plain data, so
that any of the three gives the same numbers; the caller records each answer as it arrives.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from typing import Any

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
    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers or 1, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
    else:
        try:
            client = Client(scheduler, timeout=SCHEDULER_TIMEOUT_S)
        except (OSError, TimeoutError, ValueError) as exc:
            raise RuntimeError(f"--scheduler {scheduler}: no Dask scheduler answered within "
                               f"{SCHEDULER_TIMEOUT_S:g} s ({exc})") from None
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
