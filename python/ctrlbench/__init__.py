"""ctrlbench from Python: suites run in memory, their reports as dicts, DataFrames and NumPy
arrays, and controllers written in Python that run like built-ins.

    import ctrlbench
    report = ctrlbench.run("benchmarks/suites/paper.json")
    report.table(rows="runs")                 # a pandas DataFrame
    run = report["ic-1.0"]
    run.metrics["settling_time"], run.t, run.q  # NumPy arrays over the run's memory

docs/python.md describes every call; the C++ library API (core/run/run_api.hpp) does the work.
"""

import atexit
import json
import os

from . import _ctrlbench
from ._controller import Controller, Parameter, Reference, register
from ._errors import SuiteError
from ._report import Report, Run, compare, read_report
from . import _tuning
from ._tuning import Tuning

__version__ = _ctrlbench.version
NominalModel = _ctrlbench.NominalModel

__all__ = ["Controller", "NominalModel", "Parameter", "Reference", "Report", "Run", "Suite",
           "SuiteError", "Tuning", "compare", "components", "controllers", "describe", "load_plugin",
           "load_suite", "metrics", "read_report", "register", "run", "simulate", "tune"]


class Suite:
    """A suite read and checked: every run validated, defaults filled in, sweeps expanded.

    ``name``, ``description``, ``file``, ``ids``, ``len(suite)``, and ``runs``: each run
    resolved, as a dict."""

    def __init__(self, handle):
        self._handle = handle

    name = property(lambda self: self._handle.name)
    description = property(lambda self: self._handle.description)
    file = property(lambda self: self._handle.file)
    sha256 = property(lambda self: self._handle.sha256)

    @property
    def ids(self):
        return self._handle.ids()

    @property
    def runs(self):
        return [json.loads(self._handle.resolved(k)) for k in range(len(self._handle))]

    def __len__(self):
        return len(self._handle)

    def __repr__(self):
        return f"<ctrlbench.Suite {self.name}: {len(self)} runs>"


def _json_text(document):
    try:
        return json.dumps(document, allow_nan=False)
    except ValueError as error:
        raise SuiteError(f"<dict>: {error}: JSON has no NaN or infinity", "<dict>", None, "",
                         str(error)) from None


def load_suite(suite, *, max_runs=None, allow_suite_plugins=False, default_gains=False):
    """A suite from a file path or a dict in the suite format (docs/suite-format.md).

    Every run is validated before anything runs; bad input raises SuiteError with the
    command line's message. As with ``ctrlbench run``: at most ``max_runs`` runs (100000 by
    default), the plugins a suite file names load only with ``allow_suite_plugins=True``, and a
    suite's "tuned" file applies unless ``default_gains=True``."""
    if isinstance(suite, Suite):
        return suite
    limit = _ctrlbench.default_max_runs if max_runs is None else int(max_runs)
    if isinstance(suite, dict):
        return Suite(_ctrlbench.parse_suite(_json_text(_with_simulate_defaults(suite)), "<dict>",
                                            limit, allow_suite_plugins, default_gains))
    return Suite(_ctrlbench.load_suite(os.fspath(suite), limit, allow_suite_plugins,
                                       default_gains))


def _with_simulate_defaults(suite):
    """A suite dict with what simulate() fills in: a run (or a sweep's run template) on the
    default arm that gives no initial state, in itself or in the suite's defaults, starts from
    the paper's. A suite file gets no such default: it is the record of a benchmark."""
    defaults = suite.get("defaults", {})
    if not isinstance(defaults, dict) or "plant" in defaults or "initial_state" in defaults:
        return suite
    filled = dict(suite)

    def fill(run):
        if isinstance(run, dict) and "plant" not in run and "initial_state" not in run:
            return {**run, "initial_state": _PAPER_INITIAL_STATE}
        return run

    if isinstance(suite.get("runs"), list):
        filled["runs"] = [fill(run) for run in suite["runs"]]
    def sets_plant(sweep):  # a sweep whose grid chooses the arm chooses its initial state too
        grid = sweep.get("grid", [])
        paths = list(grid) if isinstance(grid, dict) else [
            axis.get("path") for axis in grid if isinstance(axis, dict)] if isinstance(
                grid, list) else []
        return any(isinstance(path, str) and path.split(".")[0] in ("plant", "initial_state")
                   for path in paths)

    if isinstance(suite.get("sweeps"), list):
        filled["sweeps"] = [
            {**sweep, "run": fill(sweep.get("run", {}))}
            if isinstance(sweep, dict) and not sets_plant(sweep) else sweep
            for sweep in suite["sweeps"]]
    return filled


def _python_provenance(document):
    """The Python controllers the runs used, for the report's provenance."""
    from ._controller import _python_classes
    used = sorted({entry["controller"].get("type") for entry in document["runs"]}
                  & set(_python_classes))
    entries = []
    for name in used:
        cls = _python_classes[name]
        module = getattr(cls, "__module__", "")
        entries.append({"name": name, "origin": "python", "class": f"{module}.{cls.__qualname__}"})
    return entries


def _report(document, handles):
    python_controllers = _python_provenance(document)
    if python_controllers:
        document["provenance"]["python_controllers"] = python_controllers
    entries = document["runs"]
    return Report(document, [Run(entry, handle) for entry, handle in zip(entries, handles)])


def run(suite, jobs=0, only=None, sweep=None):
    """Runs a suite (a path, a dict or a Suite) in memory and returns its Report.

    jobs: threads (0: one per hardware thread). only: a run id or a list of them. sweep: a sweep
    id or a list of them, whose runs to run (with only, the runs either names), as
    `ctrlbench run --sweep`. The GIL is released while the runs execute (Python threads go on; a
    Python controller takes it for each update), and Ctrl-C stops the runs in flight and raises
    KeyboardInterrupt."""
    loaded = load_suite(suite)
    ids = [only] if isinstance(only, str) else list(only or [])
    sweeps = [sweep] if isinstance(sweep, str) else list(sweep or [])
    text, handles = _ctrlbench.run_suite(loaded._handle, int(jobs), ids, sweeps)
    return _report(json.loads(text), handles)


def tune(suite, jobs=0, sections=None, controllers=None, replicates=None):
    """Tunes the controllers of a suite's "tuning" sections (a path, a dict or a Suite) as
    ``ctrlbench tune`` does, in memory, and returns the Tuning: tuned.json's document, its
    tables (``table()``), the tuned gains (``params(controller)``) and ``save(dir)``. The same
    suite and seeds give the same document as the command.

    jobs: threads for each candidate's training cases (0: one per hardware thread).
    sections, controllers: the ids and controller types to tune (a name or a list), as
    ``--sections`` and ``--controllers``; all by default. replicates: every section's optimizer
    replicates, as ``--replicates``. A controller written in Python is tuned like a built-in
    one; it takes the GIL for each update, as in ``run``. Ctrl-C stops the tuning and raises
    KeyboardInterrupt."""
    loaded = load_suite(suite)
    as_list = lambda value: [value] if isinstance(value, str) else list(value or [])  # noqa: E731
    return _tuning.tune(loaded._handle, int(jobs), as_list(sections), as_list(controllers),
                        0 if replicates is None else int(replicates))


# The initial state of the paper's runs B (and of ic-1.0), for simulate() on the default arm.
_PAPER_INITIAL_STATE = {"q": [1.0, 1.0], "dq": [0.1, 0.1]}


def simulate(controller="aptbc", params=None, *, plant=None, reference=None, disturbance=None,
             initial_state=None, horizon=None, id="run", **settings):
    """One run without a suite file; returns its Run.

    Each argument is the member of a suite's run with the same name (docs/suite-format.md), and
    what is not given takes the suite format's default (the paper's two-link arm, reference and
    disturbance; on that arm, the paper's initial state q = [1, 1] rad, dq = [0.1, 0.1] rad/s):
    ``controller`` a type name (``params`` its parameters) or a dict;
    ``plant``, ``reference``, ``disturbance`` a type name or a dict; ``initial_state`` a dict
    or ``(q, dq)``; ``settings`` any other member (mode, integrator, log_period, metrics,
    actuator, sensing, ...)."""
    run_json = {"id": id}
    if isinstance(controller, dict):
        run_json["controller"] = dict(controller)
        if params is not None:
            run_json["controller"]["params"] = params
    else:
        run_json["controller"] = {"type": controller, "params": params or {}}
    for key, value in (("plant", plant), ("reference", reference),
                       ("disturbance", disturbance)):
        if value is not None:
            run_json[key] = {"type": value} if isinstance(value, str) else value
    if initial_state is None and plant is None:
        initial_state = _PAPER_INITIAL_STATE
    if initial_state is not None:
        if isinstance(initial_state, dict):
            run_json["initial_state"] = initial_state
        else:
            q, dq = initial_state
            run_json["initial_state"] = {"q": list(map(float, q)), "dq": list(map(float, dq))}
    if horizon is not None:
        run_json["horizon"] = horizon
    run_json.update(settings)
    handle = _ctrlbench.simulate_run(_json_text(run_json), "<simulate>")
    entry = json.loads(handle.entry)
    return Run(entry, handle)


def components(kind="controllers"):
    """The registered components of a kind (controllers, plants, references, disturbances):
    a list of dicts with name, summary and origin (built-in, python, or a plugin's file)."""
    return [{"name": name, "summary": summary, "origin": origin}
            for name, summary, origin in _ctrlbench.components(kind)]


def controllers():
    """The registered controllers: a list of dicts with name, summary and origin."""
    return components("controllers")


def describe(name):
    """A controller's description, as ``ctrlbench describe NAME --json``: summary, origin,
    parameters (type, default, range, unit, meaning), internal states and the declared
    settling bound for its defaults."""
    return json.loads(_ctrlbench.describe(name))


def metrics():
    """Every metric a run computes: a list of dicts with name (its key in ``Run.metrics``), unit,
    definition and which way is better. ``Report.table(metrics=...)`` takes these names, a
    settling time with its band: "settling_time@0.01"."""
    return [{"name": name, "unit": unit, "definition": definition, "better": better}
            for name, unit, definition, better in _ctrlbench.metric_declarations()]


def load_plugin(file):
    """Loads a controller plugin (a .so built against this ctrlbench, docs/plugins.md), as
    ``ctrlbench run --plugin FILE`` does; returns the names of its controllers, which every run
    can then use. Loading a library runs its code: load only what you trust."""
    return list(_ctrlbench.load_plugin(os.fspath(file)))


# The registry outlives the interpreter: its Python controllers are dropped while Python objects
# can still be released.
atexit.register(_ctrlbench.forget_python_controllers)
