"""The fuzzy core's public API: load a knowledge base, infer on arrays of percepts.

>>> kb = load_knowledge([shipped_knowledge()])
>>> result = kb.infer({"value": value_image, "coi_distance": distance_image})
>>> result.outputs["edge_hardness"].shape == value_image.shape
True
"""
from __future__ import annotations

import os
from collections.abc import Mapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from queue import Empty
from typing import Iterator

import numpy as np

from ..errors import KbpaintError, Problem, ProblemLog
from ..processes import can_fork, started
from .compiled import Compiled
from .defuzzify import defuzzify, reduce_contributions
from .kernel import warm_up
from .loader import Reader
from .model import Knowledge, Rule, Variable
from .resolve import never_firing, resolve

#: Bytes of scratch memory one chunk of samples may use (the aggregated sets dominate).
CHUNK_BYTES = 16 * 2**20
#: From this many samples on, work is shared among forked processes rather than threads.
FORK_FROM = 250_000


def shipped_knowledge() -> Path:
    """The directory of the knowledge base that ships with kbpaint."""
    return Path(str(resources.files("kbpaint.knowledge")))


@lru_cache(maxsize=1)
def _shipped() -> "KnowledgeBase":
    return load_knowledge([shipped_knowledge()])


def shipped_parameters() -> dict[str, float]:
    """The shipped knowledge's parameter values, loaded once per process."""
    return _shipped().parameters


@lru_cache(maxsize=1)
def shipped_outputs() -> dict[str, tuple[float, tuple[float, float]]]:
    """The shipped knowledge's outputs (the annotations contract): name -> (default, range),
    read from its annotations.yaml alone (compiling the whole knowledge for them costs
    0.7 s), unless a default or range there is an expression of parameters."""
    reader = Reader(ProblemLog())
    reader.read_file(shipped_knowledge() / "annotations.yaml")
    outputs = [v for v in reader.kb.variables.values() if v.is_output]
    plain = all(isinstance(v.raw_default, (int, float)) and all(isinstance(r, (int, float)) for r in v.range)
                for v in outputs)
    if outputs and plain:
        return {v.name: (float(v.raw_default), tuple(float(r) for r in v.range)) for v in outputs}
    return {v.name: (v.default, v.range) for v in _shipped().outputs}


def _read(paths, style, params) -> tuple[Knowledge, ProblemLog, Compiled | None]:
    log = ProblemLog()
    reader = Reader(log)
    paths = [Path(p) for p in ([paths] if isinstance(paths, (str, os.PathLike)) else paths)]
    for p in paths:
        reader.read_path(p)
    if style:
        reader.read_style(style, [p for p in paths if p.is_dir()] or [shipped_knowledge()])
    kb = reader.kb
    resolve(kb, log, params)
    compiled = None
    if not log.has_errors:
        compiled = Compiled(kb)
        never_firing(kb, compiled.strength_of_rule, log)
    return kb, log, compiled


@dataclass
class Check:
    """Every problem found in a knowledge base, and the knowledge base when it has no errors."""

    problems: list[Problem]
    knowledge_base: "KnowledgeBase | None"

    @property
    def errors(self) -> list[Problem]:
        return [p for p in self.problems if p.severity == "error"]


def check_knowledge(paths, *, style: str | None = None, params: Mapping[str, float] | None = None) -> Check:
    """Load a knowledge base like :func:`load_knowledge`, reporting problems instead of raising."""
    kb, log, compiled = _read(paths, style, params)
    warnings = [p for p in log.problems if p.severity != "error"]
    return Check(log.problems, None if log.has_errors else KnowledgeBase(kb, compiled, warnings))


def load_knowledge(paths, *, style: str | None = None, params: Mapping[str, float] | None = None
                   ) -> "KnowledgeBase":
    """Load, check and compile a knowledge base.

    Parameters
    ----------
    paths : path or sequence of paths
        Knowledge files and directories, in order (e.g. ``[shipped_knowledge(), my_dir]``
        to extend the shipped knowledge, ``[my_dir]`` to replace it).
    style : str, optional
        A style name (from the ``styles/`` folders of the given directories) or a style file.
    params : mapping, optional
        Parameter values that override the files and the style.

    Raises
    ------
    KbpaintError
        With every problem found, each located at file:line:column.
    """
    check = check_knowledge(paths, style=style, params=params)
    if check.knowledge_base is None:
        raise KbpaintError(check.problems)
    return check.knowledge_base


class Inputs(Mapping):
    """The inputs as the rules read them: float64, clipped to their variables' ranges,
    flattened. :meth:`at` converts one chunk (in the process that infers it); indexing by
    name the whole input, converted on first use."""

    def __init__(self, raw: dict[str, np.ndarray], bounds: dict[str, tuple | None]):
        self._raw, self._bounds, self._whole = raw, bounds, {}

    def at(self, sl: slice) -> dict[str, np.ndarray]:
        return {name: self._converted(name, a[sl]) for name, a in self._raw.items()}

    def _converted(self, name: str, a: np.ndarray) -> np.ndarray:
        a = np.asarray(a, dtype=np.float64)  # no copy when already float64
        b = self._bounds[name]
        return a if b is None else np.clip(a, *b)

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self._whole:
            self._whole[name] = self._converted(name, self._raw[name])
        return self._whole[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._raw)

    def __len__(self) -> int:
        return len(self._raw)


@dataclass
class InputReport:
    """What happened to one percept on its way in."""

    name: str
    clipped_low: int = 0
    clipped_high: int = 0


class KnowledgeBase:
    """A compiled knowledge base. Evaluate it with :meth:`infer`."""

    def __init__(self, knowledge: Knowledge, compiled: Compiled, warnings: list[Problem]):
        self.knowledge = knowledge
        self.compiled = compiled
        self.warnings = warnings

    def __repr__(self) -> str:
        style = f", style {self.knowledge.style}" if self.knowledge.style else ""
        return (f"<KnowledgeBase: {len(self.rules)} rules, {len(self.inputs)} inputs, {len(self.outputs)} outputs, "
                f"{len(self.knowledge.parameters)} parameters{style}>")

    @property
    def rules(self) -> list[Rule]:
        """The enabled rules, in evaluation order."""
        return self.compiled.rules

    @property
    def inputs(self) -> list[Variable]:
        """The input variables the enabled rules read."""
        return [self.knowledge.variables[n] for n in self.compiled.inputs]

    @property
    def outputs(self) -> list[Variable]:
        return [p.variable for p in self.compiled.outputs.values()]

    @property
    def parameters(self) -> dict[str, float]:
        return dict(self.knowledge.values)

    def warm_up(self) -> None:
        """Start loading the compiled defuzzifier in the background (:func:`.kernel.warm_up`),
        so that it is ready when :meth:`infer` is first called after other work."""
        if self.compiled.sampled.plans:
            warm_up()

    def infer(self, percepts: Mapping[str, np.ndarray], *, workers: int | None = None) -> "Inference":
        """Evaluate every output on arrays of percepts (any shape, all the same).

        Inputs outside a variable's range are clipped and counted; a NaN is an error.
        Where no rule fires an output takes its ``default`` (counted in ``unfired``).
        ``workers`` (default: the cores) share large inputs among forked processes, or
        among threads where forking is impossible (inside a daemonic process such as a
        ``multiprocessing.Pool`` worker); the numbers do not depend on it.
        """
        x, shape, reports = self._inputs(percepts)
        n = int(np.prod(shape)) if shape else 1
        outputs = {name: np.empty(n) for name in self.compiled.outputs}
        unfired = {name: 0 for name in self.compiled.outputs}
        dominant = {name: np.empty(n, np.int16) for name, plan in self.compiled.outputs.items() if plan.contributions}
        chunk = self.chunk_size()
        starts = list(range(0, n, chunk))

        def run(start):
            sl = slice(start, min(start + chunk, n))
            return sl, self._chunk(x.at(sl), sl.stop - sl.start)

        workers = workers or min(os.cpu_count() or 1, max(len(starts), 1))
        if workers > 1 and n >= FORK_FROM and can_fork():
            self._forked(run, starts, workers, outputs, unfired, dominant)
        elif workers > 1 and len(starts) > 1:
            with ThreadPoolExecutor(workers) as pool:
                results = pool.map(run, starts)
                self._collect(results, outputs, unfired, dominant)
        else:
            self._collect(map(run, starts), outputs, unfired, dominant)
        return Inference(self, {k: v.reshape(shape) for k, v in outputs.items()}, x, shape, reports, unfired, dominant)

    def _forked(self, run, starts, workers, outputs, unfired, dominant):
        """Chunks shared out among forked processes that write into shared memory.

        Numpy's many short operations keep threads waiting on the interpreter; processes
        do not. The children inherit the inputs (copy-on-write) and write each output, and
        its dominant rules, into arrays on an anonymous shared mapping, which then become
        ``outputs`` and ``dominant`` as they are (nothing copied back); a chunk's result
        does not depend on which process ran it.
        """
        import mmap
        import multiprocessing as mp

        if self.compiled.sampled.plans:
            self.compiled.sampled.load()
        names, ruled = list(outputs), list(dominant)
        n = next(iter(outputs.values())).size if outputs else 0
        memory = mmap.mmap(-1, max(8, 8 * n * len(names) + 2 * n * len(ruled)))  # MAP_SHARED: the children write here
        shared = np.ndarray((len(names), n), np.float64, buffer=memory)
        shared_dominant = np.ndarray((len(ruled), n), np.int16, buffer=memory, offset=8 * n * len(names))
        ctx = mp.get_context("fork")
        queue = ctx.Queue()

        def work(mine):
            try:
                counts = dict.fromkeys(names, 0)
                self._collect(map(run, mine), {name: shared[k] for k, name in enumerate(names)}, counts,
                              {name: shared_dominant[k] for k, name in enumerate(ruled)})
                queue.put(("ok", counts))
            except BaseException as exc:  # reported to the parent, which raises it
                queue.put(("error", f"{type(exc).__name__}: {exc}"))

        procs = [ctx.Process(target=work, args=(starts[i::workers],), daemon=True) for i in range(workers)]
        started(procs)
        results = []
        while len(results) < len(procs):
            try:
                results.append(queue.get(timeout=0.5))
            except Empty:
                dead = [p for p in procs if p.exitcode not in (None, 0)]
                if dead and queue.empty():
                    raise RuntimeError(f"inference worker died (exit code {dead[0].exitcode})") from None
        for proc in procs:
            proc.join()
        errors = [msg for status, msg in results if status == "error"]
        if errors:
            raise RuntimeError("inference worker failed: " + "; ".join(errors))
        for k, name in enumerate(names):
            outputs[name] = shared[k]
            unfired[name] += sum(counts[name] for _, counts in results)
        for k, name in enumerate(ruled):
            dominant[name] = shared_dominant[k]

    @staticmethod
    def _collect(results, outputs, unfired, dominant):
        for sl, (vals, fired, ruling) in results:
            for name, v in vals.items():
                outputs[name][sl] = v
                unfired[name] += (sl.stop - sl.start) - fired[name]
            for name, index in ruling.items():
                dominant[name][sl] = index

    def chunk_size(self) -> int:
        """Samples per chunk: the (R, n) aggregated sets of outputs outside the compiled kernel
        dominate the scratch memory; the kernel itself needs only the activations."""
        grid = [p.x.size for p in self.compiled.outputs.values() if p.method != "sampled_centroid"]
        per_sample = 8 * (4 * max(grid, default=0) + 2 * len(self.compiled.rules) + 64)
        return int(np.clip(CHUNK_BYTES // per_sample, 1024, 262144))

    def _inputs(self, percepts: Mapping[str, np.ndarray]):
        """The percepts the rules read, checked (real numbers, one shape, no NaN) and counted
        against their variables' ranges, as :class:`Inputs` (converted a chunk at a time)."""
        missing = [n for n in self.compiled.inputs if n not in percepts]
        if missing:
            raise KbpaintError(f"missing percept(s): {', '.join(missing)}",
                               hint=f"the rules read: {', '.join(self.compiled.inputs)}")
        shape = None
        raw, bounds, reports = {}, {}, []
        for name in self.compiled.inputs:
            a = np.asarray(percepts[name])
            if not np.issubdtype(a.dtype, np.number) or np.iscomplexobj(a):
                raise KbpaintError(f"percept '{name}' must be real numbers, got dtype {a.dtype}")
            if shape is None:
                shape = a.shape
            elif a.shape != shape:
                raise KbpaintError(f"percept '{name}' has shape {a.shape}, others have {shape}",
                                   hint="all percepts describe the same pixels")
            a = a.ravel()
            nan = int(np.count_nonzero(np.isnan(a)))
            if nan:
                raise KbpaintError(f"percept '{name}' has {nan} NaN value(s) (first at flat index "
                                   f"{int(np.flatnonzero(np.isnan(a))[0])})", hint="fill or mask them before inference")
            lo, hi = (np.float64(b) for b in self.knowledge.variables[name].range)  # compared as float64
            rep = InputReport(name, int(np.count_nonzero(a < lo)), int(np.count_nonzero(a > hi)))
            raw[name] = a
            bounds[name] = (lo, hi) if rep.clipped_low or rep.clipped_high else None
            reports.append(rep)
        if shape is None:  # no rule reads anything: constant conditions
            shape = np.asarray(next(iter(percepts.values()))).shape if percepts else ()
        return Inputs(raw, bounds), shape, reports

    def _chunk(self, x: dict[str, np.ndarray], n: int):
        """Every output's values on one chunk, how many of its samples some rule fired for,
        and which rule dominated each sample (:func:`dominant_rules`' indices)."""
        memo: dict = {}
        strengths = [self.compiled.strength(i, x, memo) for i in range(len(self.compiled.rules))]
        entries = {name: reduce_contributions(plan, [strengths[r] for r, _, _ in plan.contributions])
                   for name, plan in self.compiled.outputs.items()}
        values, fired = {}, {}
        for name, plan in self.compiled.outputs.items():
            if plan.method != "sampled_centroid":
                values[name], mask = defuzzify(plan, entries[name], n)
                fired[name] = int(np.count_nonzero(mask))
        sampled = self.compiled.sampled
        if sampled.plans:
            v, f = sampled([entries[name] for name in sampled.names], n)
            values.update(v)
            fired.update(f)
        ruling = {name: d.index for name, d in dominant_rules(self.compiled, strengths.__getitem__).items()}
        return values, fired, ruling


@dataclass(frozen=True)
class DominantRules:
    """For one output: at each sample the index into ``ids`` of the rule with the highest
    activation among those concluding it (the first of equals), -1 where none fires."""

    index: np.ndarray
    ids: list[str]

    def at(self, flat: int) -> str | None:
        i = int(self.index.ravel()[flat])
        return self.ids[i] if i >= 0 else None


def _concluding(compiled: Compiled, name: str) -> list[int]:
    """The rules that conclude output ``name``, by index, in the order their dominance is indexed."""
    return list(dict.fromkeys(r for r, _, _ in compiled.outputs[name].contributions))


def dominant_rules(compiled: Compiled, strength, names=None) -> dict[str, DominantRules]:
    """:class:`DominantRules` of each output in ``names`` (default: all), each rule's
    activation computed once by ``strength(rule_index)``, so the memory held is one
    activation and a best-so-far per output, not every rule's map."""
    names = list(compiled.outputs) if names is None else [n for n in names if n in compiled.outputs]
    ids = {n: _concluding(compiled, n) for n in names}
    best: dict[str, np.ndarray] = {}
    index: dict[str, np.ndarray] = {}
    for r in sorted({r for rules in ids.values() for r in rules}):
        a = np.asarray(strength(r), np.float32)
        for n in names:
            if r not in ids[n]:
                continue
            k = ids[n].index(r)
            if n not in best:
                best[n] = a.copy()
                index[n] = np.where(a > 0, k, -1).astype(np.int16)
            else:
                better = a > best[n]
                index[n][better] = k
                np.maximum(best[n], a, out=best[n])
    return {n: DominantRules(index[n], [compiled.rules[r].id for r in ids[n]]) for n in names if n in index}


class Firing(Mapping):
    """Rule id -> activation array, computed on access from the percepts given to ``infer``
    (each access recomputes it; so leave those arrays unchanged while you use the result)."""

    def __init__(self, inference: "Inference"):
        self._inf = inference

    def __getitem__(self, rule_id: str) -> np.ndarray:
        comp = self._inf.knowledge_base.compiled
        if rule_id not in comp.rule_index:
            raise KeyError(rule_id)
        return comp.strength(comp.rule_index[rule_id], self._inf.inputs).reshape(self._inf.shape)

    def __iter__(self) -> Iterator[str]:
        return iter(self._inf.knowledge_base.compiled.rule_index)

    def __len__(self) -> int:
        return len(self._inf.knowledge_base.compiled.rule_index)


@dataclass
class Inference:
    """The result of :meth:`KnowledgeBase.infer`.

    ``outputs[name]`` is each output's crisp value per sample, in the percepts' shape;
    ``firing[rule_id]`` each rule's activation (condition strength times weight);
    ``inputs`` the clipped, flattened inputs; ``clipped`` what was clipped, per input;
    ``unfired[name]`` how many samples took the output's default because no rule fired;
    ``dominant[name]`` which of its rules dominated each sample (:meth:`dominant_rules`).
    """

    knowledge_base: KnowledgeBase
    outputs: dict[str, np.ndarray]
    inputs: Inputs
    shape: tuple
    clipped: list[InputReport]
    unfired: dict[str, int]
    dominant: dict[str, np.ndarray]
    firing: Firing = field(init=False)

    def __post_init__(self):
        self.firing = Firing(self)

    def __repr__(self) -> str:
        return (f"<Inference of {len(self.knowledge_base.rules)} rules on {self.shape}: "
                f"outputs {', '.join(self.outputs)}>")

    def dominant_rules(self, names=None) -> dict[str, DominantRules]:
        """Per output (default: every output), which rule dominated it at each sample,
        as :class:`DominantRules` in the percepts' shape."""
        comp = self.knowledge_base.compiled
        names = list(comp.outputs) if names is None else names
        return {n: DominantRules(self.dominant[n].reshape(self.shape), [comp.rules[r].id for r in _concluding(comp, n)])
                for n in names if n in self.dominant}

