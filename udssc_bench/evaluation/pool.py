"""Rollout workers: one env (one SUMO) per process, started once and reused across episodes.

``LocalPool`` (default) runs worker processes on this machine; ``RayPool`` runs the same
:class:`RolloutWorker` as Ray actors (``num_cpus=1`` each) on a local Ray or a cluster. Both take a
list of :class:`Task` and return one :class:`TaskResult` per task, in task order, so the trainer's
result does not depend on which worker ran what. A worker that dies (SUMO crash, ``kill -9``) is
replaced and its task re-run; the iteration is not lost.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from typing import Any

import numpy as np

from udssc_bench.evaluation.guard import LIMITS, Disqualified, GuardedPolicy

MAX_TRIES = 2
"""a task whose worker died (or that raised) this many times fails with the reason"""
MAX_RESTARTS_PER_WORKER = 5


@dataclass(frozen=True)
class WorkerSpec:
    """What every worker builds once: the env and the policy architecture."""

    env_id: str
    env_config: dict[str, Any]
    policy_config: dict[str, Any]
    policy_file: str | None = None
    """a submission's .onnx/.safetensors policy, for "file" tasks"""
    decision_limit_ms: float = LIMITS.decision_limit_ms
    """mean inference time per decision above which a "file" policy is disqualified"""
    decision_timeout_s: float = LIMITS.decision_timeout_s
    """an ONNX decision running longer is stopped (its process killed) and disqualified"""
    episode_budget_s: float = LIMITS.episode_budget_s
    """decision time of one episode above which a "file" policy is disqualified"""
    memory_mib: int = LIMITS.memory_mib
    """address space of an ONNX policy's own process"""


@dataclass(frozen=True)
class Task:
    """One episode. ``kind``: "candidate" (θ + sign·σ·ε(index)), "theta" (θ itself), "idm"
    (α = 0, no policy), "file" (the spec's policy file, guarded) or "builtin" (the built-in
    driver ``name`` of :mod:`udssc_bench.evaluation.builtin`: a degenerate policy, a reference
    or the shield's driver, each at its own α)."""

    kind: str
    seed: int
    index: int = 0
    sign: float = 0.0
    alpha: float | None = None
    """α for this episode (None: the env's)"""
    name: str = ""
    """"builtin" tasks: the policy's name"""
    perturb: tuple[tuple[str, Any], ...] = ()
    """this episode's perturbation levels, (field, level) pairs (``udssc_bench.perturbations``)"""


@dataclass(frozen=True)
class ThetaMsg:
    """The parameters of an iteration, and how a worker makes a candidate of them."""

    version: int
    theta: np.ndarray
    candidates: Callable[[np.ndarray, int, float], np.ndarray] | None = None
    """(θ, index, sign) → the candidate's θ, picklable (ES's :class:`udssc_bench.es.noise.
    CandidateNoise`); None: the pool plays θ itself only"""


@dataclass
class TaskResult:
    episode_return: float
    collided: bool
    env_steps: int
    sim_steps: int
    mean_speed_mps: float
    worker_pid: int = 0
    extra: dict = field(default_factory=dict)


def _result(res, extra: dict | None = None) -> TaskResult:
    return TaskResult(
        res.episode_return,
        res.collided,
        res.env_steps,
        res.sim_steps,
        res.mean_speed_mps,
        os.getpid(),
        {
            "mean_v_std_mps": res.mean_v_std_mps,
            "ttc_min_s": res.ttc_min_s,
            "metrics": res.metrics,
            "reward_terms": res.reward_terms,
            **(extra or {}),
        },
    )


def _one_torch_thread() -> None:
    """Parallelism is processes: a torch thread pool per worker would oversubscribe the cores
    (two workers × two threads on two cores made a 3 ms decision take 60–90 ms)."""
    import torch

    torch.set_num_threads(1)


class RolloutWorker:
    """Holds one env and one policy; plays the tasks it is given (also the Ray actor class)."""

    def __init__(self, spec: WorkerSpec) -> None:
        from udssc_bench.registry import make

        self.env = make(spec.env_id, **spec.env_config)
        self._policy = None  # the trainer's network, built at the first θ task (torch)
        self.msg: ThetaMsg | None = None
        self.spec = spec
        self._file_policy: GuardedPolicy | None = None
        self._file_closer = None
        self._file_verdict: str | None = None  # a disqualification sticks to the file

    @property
    def policy(self):
        """The network θ tasks run (built on first use: pools that only score need no torch)."""
        if self._policy is None:
            from udssc_bench.nets import PolicyConfig, build_policy

            _one_torch_thread()
            self._policy = build_policy(PolicyConfig.from_dict(self.spec.policy_config))
        return self._policy

    def set_theta(self, msg: ThetaMsg) -> int:
        self.msg = msg
        return msg.version

    def run(self, task: Task) -> TaskResult:
        from udssc_bench.evaluation.rollout import run_episode

        perturb = dict(task.perturb) or None
        if task.kind in ("idm", "builtin"):
            from udssc_bench.evaluation.builtin import BUILTINS, builtin_policy

            name = "idm" if task.kind == "idm" else task.name
            alpha = BUILTINS[name].alpha if task.alpha is None or name == "idm" else task.alpha
            policy = builtin_policy(name, self.env)
            res = run_episode(self.env, policy, task.seed, alpha=alpha, perturb=perturb)
        elif task.kind == "file":
            return self._run_file(task)
        else:
            m = self.msg
            if m is None:
                raise RuntimeError("worker has no parameters yet")
            theta = m.theta
            if task.kind == "candidate":
                if m.candidates is None:
                    raise RuntimeError("candidate task without a candidate rule in ThetaMsg")
                theta = m.candidates(theta, task.index, task.sign)
            self.policy.set_flat(theta)
            res = run_episode(self.env, self.policy.act, task.seed, perturb=perturb)
        return _result(res)

    def _load_file_policy(self) -> GuardedPolicy:
        """ONNX runs in its own capped, watched process; safetensors is the built-in CNN."""
        from udssc_bench.evaluation.policies import open_policy_file

        spec = self.spec
        sandbox = (spec.memory_mib, spec.decision_timeout_s)
        if not spec.policy_file.lower().endswith(".onnx"):
            _one_torch_thread()
        policy, _, self._file_closer = open_policy_file(spec.policy_file, sandbox)
        return GuardedPolicy(policy, spec.decision_limit_ms, spec.episode_budget_s)

    def _run_file(self, task: Task) -> TaskResult:
        """An episode of an untrusted policy file; a misbehaving policy is disqualified."""
        from udssc_bench.evaluation.policy_files import PolicyFileError
        from udssc_bench.evaluation.rollout import run_episode

        try:
            if self._file_verdict is not None:
                raise Disqualified(self._file_verdict)
            if self._file_policy is None:
                self._file_policy = self._load_file_policy()
            self._file_policy.reset()
            res = run_episode(
                self.env,
                self._file_policy,
                task.seed,
                alpha=task.alpha,
                perturb=dict(task.perturb) or None,
            )
            self._file_policy.check_time()
        except (PolicyFileError, Disqualified) as exc:
            self._file_verdict = str(exc)
            self._close_file_policy()
            return TaskResult(
                float("nan"), False, 0, 0, float("nan"), os.getpid(), {"disqualified": str(exc)}
            )
        return _result(res, {"ms_per_decision": self._file_policy.ms_per_decision})

    def _close_file_policy(self) -> None:
        if self._file_closer is not None:
            self._file_closer()
        self._file_policy = self._file_closer = None

    def close(self) -> None:
        self._close_file_policy()
        self.env.close()


def _process_main(conn: Connection, spec: WorkerSpec) -> None:
    from udssc_bench.interrupts import ignore_sigint

    ignore_sigint()  # Ctrl-C goes to the parent, which stops the pool
    worker = RolloutWorker(spec)
    try:
        while True:
            kind, payload = conn.recv()
            if kind == "stop":
                break
            if kind == "theta":
                worker.set_theta(payload)
                continue
            try:
                conn.send(("ok", worker.run(payload)))
            except Exception:  # noqa: BLE001 - reported to the pool, which re-runs the task
                conn.send(("error", traceback.format_exc()))
    except (EOFError, KeyboardInterrupt):
        pass
    finally:
        worker.close()


class WorkerError(RuntimeError):
    """A task failed on every try."""


def _requeue(queue: list[int], tries: list[int], t: int, task: Task, error: str) -> None:
    """Put a failed task back at the front of the queue, or give up after MAX_TRIES."""
    tries[t] += 1
    if tries[t] >= MAX_TRIES:
        raise WorkerError(f"task {task} failed {tries[t]} times:\n{error}")
    queue.insert(0, t)


class _Pool:
    """Context-manager behaviour shared by the pools."""

    def close(self) -> None:
        raise NotImplementedError

    def terminate(self) -> None:
        """Stop every worker at once (after an error or Ctrl-C: their episodes are not needed)."""
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, exc_type, *exc: object) -> None:
        if exc_type is None:
            self.close()
        else:
            self.terminate()


class LocalPool(_Pool):
    """``n`` worker processes on this machine (spawned: no state leaks from the parent)."""

    def __init__(self, spec: WorkerSpec, n: int) -> None:
        if n < 1:
            raise ValueError("need at least one worker")
        self.spec, self.n = spec, n
        self._ctx = mp.get_context("spawn")
        self._msg: ThetaMsg | None = None
        self.restarts = 0
        self._procs: list[Any] = [None] * n
        self._conns: list[Connection | None] = [None] * n
        for i in range(n):
            self._start(i)

    def _start(self, i: int) -> None:
        parent, child = self._ctx.Pipe()
        # not a daemon: a worker may start a child of its own (an ONNX policy's sandbox); it
        # exits on its own when the pipe to this process closes
        proc = self._ctx.Process(target=_process_main, args=(child, self.spec), daemon=False)
        proc.start()
        child.close()
        self._procs[i], self._conns[i] = proc, parent
        if self._msg is not None:
            with contextlib.suppress(BrokenPipeError, OSError):  # dead on arrival: run() sees it
                parent.send(("theta", self._msg))

    def _restart(self, i: int) -> None:
        self.restarts += 1
        if self.restarts > MAX_RESTARTS_PER_WORKER * self.n:
            raise WorkerError(
                f"workers died {self.restarts} times; the env cannot run here (see the worker "
                "tracebacks above)"
            )
        proc = self._procs[i]
        if proc is not None and proc.is_alive():
            proc.kill()
        if proc is not None:
            proc.join(timeout=5)
        self._start(i)

    @property
    def pids(self) -> list[int]:
        return [p.pid for p in self._procs]

    def set_theta(self, msg: ThetaMsg) -> None:
        self._msg = msg
        for i, conn in enumerate(self._conns):
            try:
                conn.send(("theta", msg))
            except (BrokenPipeError, OSError):
                self._restart(i)

    def run(self, tasks: list[Task]) -> list[TaskResult]:
        """Play every task; results in task order."""
        results: list[TaskResult | None] = [None] * len(tasks)
        tries = [0] * len(tasks)
        queue = list(range(len(tasks)))
        busy: dict[int, int] = {}  # worker → task
        while queue or busy:
            for i in range(self.n):
                if i not in busy and queue:
                    t = queue.pop(0)
                    try:
                        self._conns[i].send(("task", tasks[t]))
                        busy[i] = t
                    except (BrokenPipeError, OSError):
                        queue.insert(0, t)
                        self._restart(i)
            ready = wait([self._conns[i] for i in busy] + [self._procs[i].sentinel for i in busy])
            for i in list(busy):
                conn, proc = self._conns[i], self._procs[i]
                if conn in ready or proc.sentinel in ready:
                    t = busy.pop(i)
                    try:
                        status, payload = conn.recv()
                    except (EOFError, OSError):  # the worker died mid-episode
                        status, payload = "died", f"worker pid {proc.pid} died"
                        self._restart(i)
                    if status == "ok":
                        results[t] = payload
                        continue
                    _requeue(queue, tries, t, tasks[t], payload)
        return results  # type: ignore[return-value]

    def close(self) -> None:
        # every worker is told first, then awaited: they shut down (SUMO, the interpreter) at once
        for conn in self._conns:
            with contextlib.suppress(BrokenPipeError, OSError):
                conn.send(("stop", None))
        for proc in self._procs:
            proc.join(timeout=10)
            if proc.is_alive():
                proc.kill()

    def terminate(self) -> None:
        for proc in self._procs:
            if proc.is_alive():
                proc.kill()
        for proc in self._procs:
            proc.join(timeout=5)


class RayPool(_Pool):
    """The same workers as Ray actors (``num_cpus=1``); dead actors are replaced."""

    def __init__(self, spec: WorkerSpec, n: int, address: str | None = None) -> None:
        try:
            import ray
        except ImportError as exc:
            raise ImportError("the Ray backend needs Ray: pip install 'udssc-bench[ray]'") from exc
        self.ray = ray
        if not ray.is_initialized():
            ray.init(
                address=address,
                num_cpus=None if address else n,
                include_dashboard=False,
                log_to_driver=False,
            )
        self.spec, self.n, self.restarts = spec, n, 0
        self._cls = ray.remote(num_cpus=1, max_restarts=0)(RolloutWorker)
        self._actors = [self._cls.remote(spec) for _ in range(n)]
        self._msg: ThetaMsg | None = None

    def _replace(self, i: int) -> None:
        self.restarts += 1
        self.ray.kill(self._actors[i], no_restart=True)
        self._actors[i] = self._cls.remote(self.spec)
        if self._msg is not None:
            self.ray.get(self._actors[i].set_theta.remote(self._msg))

    @property
    def pids(self) -> list[int]:
        import os as _os

        return [
            self.ray.get(a.__ray_call__.remote(lambda self: _os.getpid())) for a in self._actors
        ]

    def set_theta(self, msg: ThetaMsg) -> None:
        self._msg = msg
        ref = self.ray.put(msg)
        self.ray.get([a.set_theta.remote(ref) for a in self._actors])

    def run(self, tasks: list[Task]) -> list[TaskResult]:
        from ray.exceptions import RayActorError, RayTaskError

        results: list[TaskResult | None] = [None] * len(tasks)
        tries = [0] * len(tasks)
        queue = list(range(len(tasks)))
        busy: dict[Any, tuple[int, int]] = {}  # ref → (worker, task)
        free = list(range(self.n))
        while queue or busy:
            while free and queue:
                i, t = free.pop(0), queue.pop(0)
                busy[self._actors[i].run.remote(tasks[t])] = (i, t)
            done, _ = self.ray.wait(list(busy), num_returns=1)
            for ref in done:
                i, t = busy.pop(ref)
                try:
                    results[t] = self.ray.get(ref)
                    free.append(i)
                    continue
                except RayActorError:
                    self._replace(i)
                    error = "actor died"
                except RayTaskError as exc:
                    error = str(exc)
                free.append(i)
                _requeue(queue, tries, t, tasks[t], error)
        return results  # type: ignore[return-value]

    def close(self) -> None:
        for a in self._actors:
            self.ray.kill(a, no_restart=True)


def make_pool(spec: WorkerSpec, workers: int, backend: str, ray_address: str | None = None):
    """A LocalPool ("local") or RayPool ("ray") of ``workers`` rollout workers."""
    if backend == "local":
        return LocalPool(spec, workers)
    if backend == "ray":
        return RayPool(spec, workers, ray_address)
    raise ValueError(f"unknown backend {backend!r}: use 'local' or 'ray'")
