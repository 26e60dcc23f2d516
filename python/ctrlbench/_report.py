"""A suite's report in Python: its runs with their metrics and time series, and its tables."""

import json
import os

import numpy as np

from . import _ctrlbench
from ._errors import SuiteError


class Run:
    """One run of a report.

    - ``id``, ``status`` (ok, diverged, timeout, error), ``error`` (the message of an error run,
      a Python controller's traceback included), ``controller`` (its type) and ``group``;
    - ``metrics``: a dict with the report's names (None unless ok), ``statistics``;
    - ``entry``: the run's whole entry of report.json; ``spec``: the resolved run, as a suite
      would hold it with every default filled in;
    - the time series as NumPy arrays, one row per log sample: ``t``; ``q``, ``dq``, ``qd``,
      ``dqd``, ``u`` (applied torque), ``u_cmd`` (commanded) with one column per joint;
      ``states`` and ``signals`` with one column per ``state_names`` / ``signal_names`` entry.
      For a run just executed they are read-only views of the run's own memory (no copy); ``e``
      (q - qd) is computed, so it is a new array. For a report read from a file they come from
      the run's CSV, when the report has one. None when the run has no time series.
    """

    def __init__(self, entry, handle=None, csv_file=None):
        self.entry = entry
        self._handle = handle
        self._csv_file = csv_file
        self._csv = None

    id = property(lambda self: self.entry["id"])
    status = property(lambda self: self.entry["status"])
    error = property(lambda self: self.entry.get("error"))
    metrics = property(lambda self: self.entry.get("metrics"))
    statistics = property(lambda self: self.entry.get("statistics"))
    controller = property(lambda self: self.entry["controller"].get("type"))
    group = property(lambda self: self.entry.get("group"))
    state_names = property(lambda self: list(self.entry["controller"].get("state_names", [])))
    signal_names = property(lambda self: list(self.entry["controller"].get("signal_names", [])))

    @property
    def spec(self):
        if self._handle is not None:
            return json.loads(self._handle.resolved)
        return {key: value for key, value in self.entry.items()
                if key not in ("status", "diverged", "timeout", "error", "metrics", "statistics",
                               "timeseries")}

    def _series(self, name):
        if self._handle is not None:
            return getattr(self._handle, name)
        columns = self._csv_columns()
        return None if columns is None else columns[name]

    def _csv_columns(self):
        if self._csv is None and self._csv_file is not None:
            self._csv = _read_time_series(self._csv_file, len(self.entry["initial_state"]["q"]),
                                          self.state_names, self.signal_names)
        return self._csv

    t = property(lambda self: self._series("t"))
    q = property(lambda self: self._series("q"))
    dq = property(lambda self: self._series("dq"))
    qd = property(lambda self: self._series("qd"))
    dqd = property(lambda self: self._series("dqd"))
    e = property(lambda self: self._series("e"))
    u = property(lambda self: self._series("u"))
    u_cmd = property(lambda self: self._series("u_cmd"))
    states = property(lambda self: self._series("states"))
    signals = property(lambda self: self._series("signals"))

    def timing(self, passes=20, warmup_passes=3, rate_hz=0.0):
        """What one update of this run's controller costs (``ctrlbench timing``): the run's
        logged states replayed through a fresh controller, each update timed alone. A dict:
        median_ns, p90_ns, p99_ns, p999_ns, max_ns, cv, verdict, ... For a Python controller
        this is the cost of calling Python from the simulation loop, the GIL included."""
        if self._handle is None:
            raise ValueError(f"run {self.id}: timing needs a run executed in this process, "
                             "not one read from a report")
        return json.loads(_ctrlbench.time_updates(self._handle, passes, warmup_passes,
                                                  float(rate_hz)))

    def __repr__(self):
        return f"<ctrlbench.Run {self.id}: {self.controller}, {self.status}>"


class Report:
    """The report of a suite run: ``json`` is what ``ctrlbench run`` writes to report.json for
    the same runs (its bytes differ only in what a process cannot share: nothing in the runs or
    their metrics); ``runs`` the runs in suite order, also by id: ``report["ic-1.0"]``."""

    def __init__(self, document, runs):
        self.json = document
        self.runs = runs
        self._by_id = {run.id: run for run in runs}

    @property
    def ids(self):
        return [run.id for run in self.runs]

    def __getitem__(self, run_id):
        try:
            return self._by_id[run_id]
        except KeyError:
            raise KeyError(f"no run with id {run_id!r}; ids: {', '.join(self.ids[:12])}"
                           f"{' ...' if len(self.runs) > 12 else ''}") from None

    def __iter__(self):
        return iter(self.runs)

    def __len__(self):
        return len(self.runs)

    def save(self, directory, force=False):
        """Writes the report as ``ctrlbench run --out DIRECTORY`` would: DIRECTORY/report.json,
        and DIRECTORY/runs/<id>.csv of each run whose CSV the command writes (a sweep's only
        when the sweep asks for it), each file atomically, in a locked folder. An earlier report
        there is replaced only with ``force=True``. ``ctrlbench table``, ``html`` and ``plot``,
        and ``read_report``, read the folder as they read the command's. Returns the path of
        report.json."""
        if any(run._handle is None for run in self.runs):
            raise ValueError("only a report run() made can be saved: a report read from a "
                             "folder is in that folder already")
        directory = os.fspath(directory)
        _ctrlbench.save_report(json.dumps(self.json, allow_nan=False),
                               [run._handle for run in self.runs], directory, bool(force))
        return os.path.join(directory, "report.json")

    def table(self, rows="auto", metrics=None):
        """The comparison table ``ctrlbench table`` prints, as a pandas DataFrame when pandas is
        installed, otherwise a dict of column lists. Columns are named as in the table's CSV
        form ("Ts@0.01 [s]"); numbers are at full precision, a cell without a value is NaN, and
        "unsettled" or "diverged" stay text, as in the table.

        rows: "auto" (as ``ctrlbench table``: groups of a sweep, else controllers when there are
        several, else runs), "runs", "controllers" or "groups".
        metrics: metric names (a list or a comma-separated string); by default the table's
        default columns. ``ctrlbench.metrics()`` lists them."""
        return _data_frame(_ctrlbench.comparison_table(json.dumps(self.json),
                                                        _metric_list(metrics), rows))

    def __repr__(self):
        return f"<ctrlbench.Report {self.json['suite']['name']}: {len(self.runs)} runs>"


def _metric_list(metrics):
    """Metric names as the library reads them: a comma-separated string; None: the defaults."""
    if metrics is None:
        return _ctrlbench.default_metrics()
    if isinstance(metrics, str):
        return metrics
    return ",".join(metrics)


def _data_frame(table):
    """A table of the library (labels, units, rows) as a pandas DataFrame when pandas is
    installed, otherwise a dict of column lists; columns are named as in the table's CSV form
    ("Ts@0.01 [s]")."""
    names = [f"{label} [{unit}]" if unit else label
             for label, unit in zip(table["labels"], table["units"])]
    columns = {name: [row[k] for row in table["rows"]] for k, name in enumerate(names)}
    try:
        import pandas
    except ImportError:
        return columns
    frame = pandas.DataFrame(columns, columns=names)
    frame.attrs["legend"] = table["legend"]
    return frame


def compare(report, baseline, metrics=None, *, alpha=None, level=None, resamples=None,
            seed=None):
    """The paired comparison ``ctrlbench compare REPORT --baseline B`` prints: every other
    controller against the baseline on the cases of the report's sweeps, per metric, with the
    median difference, its bootstrap interval, the Wilcoxon signed-rank test and Holm's
    adjustment over the table (docs/statistics.md). Returns a pandas DataFrame (its
    ``attrs["legend"]`` states the method) or, without pandas, a dict of column lists.

    report: a Report (from ``run``) or the path of a report.json.
    metrics: metric names (a list or a comma-separated string); by default the table's default
    columns. alpha, level, resamples and seed default to the command's."""
    if isinstance(report, Report):
        document = report.json
    else:
        document = read_report(report).json
    defaults = _ctrlbench.paired_comparison_defaults()
    pick = lambda value, name: defaults[name] if value is None else value  # noqa: E731
    table = _ctrlbench.paired_comparison(
        json.dumps(document, allow_nan=False), str(baseline), _metric_list(metrics),
        float(pick(alpha, "alpha")), float(pick(level, "level")),
        int(pick(resamples, "resamples")), int(pick(seed, "seed")))
    return _data_frame(table)


def _read_time_series(file, dof, state_names, signal_names):
    """A run's CSV read by the names in its header, as ``ctrlbench run`` writes it: t, then each
    joint series (q1, q2, ..., dq1, ...), the controller's states and signals. A file over the
    command's size limit, a header without a column the run needs, or rows of another length
    than the header raise SuiteError naming the file."""
    limit = _ctrlbench.max_time_series_bytes()
    size = os.path.getsize(file)
    if size > limit:
        detail = (f"the file has {size} bytes, more than the limit; allowed: a regular file of "
                  f"at most {limit} bytes")
        raise SuiteError(f"{file}: {detail}", file, None, "", detail)
    with open(file, encoding="utf-8", errors="replace") as stream:
        header = stream.readline().rstrip("\r\n").split(",")
    # The columns by series, as the library names them (TrajectoryLog::csv_column_groups).
    wanted = dict(_ctrlbench.csv_column_groups(dof, list(state_names), list(signal_names)))
    index = {column: k for k, column in enumerate(header)}
    missing = [column for columns in wanted.values() for column in columns if column not in index]
    if missing:
        detail = (f"the header has no column {', '.join(missing[:4])}"
                  f"{' and more' if len(missing) > 4 else ''}; allowed: the CSV `ctrlbench run` "
                  "wrote for this run")
        raise SuiteError(f"{file}:1: {detail}", file, 1, "", detail)
    data = np.loadtxt(file, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        data = np.empty((0, len(header)))
    if data.shape[1] != len(header):
        detail = (f"its rows have {data.shape[1]} values and its header {len(header)} columns; "
                  "allowed: the CSV `ctrlbench run` wrote for this run")
        raise SuiteError(f"{file}: {detail}", file, None, "", detail)
    columns = {name: data[:, [index[column] for column in names]]
               for name, names in wanted.items()}
    columns["t"] = columns["t"][:, 0]
    return columns


def _timeseries_file(folder, name):
    """The CSV a report entry names, if it is a regular file inside the report's folder: a
    report from elsewhere cannot make this read a file outside it."""
    if not isinstance(name, str):
        return None
    root = os.path.realpath(folder)
    file = os.path.realpath(os.path.join(root, name))
    if os.path.commonpath([root, file]) != root or not os.path.isfile(file):
        return None
    return file


def read_report(path):
    """A report.json written by ``ctrlbench run`` (or a folder holding one), checked as the
    ``table`` command checks it; its runs' arrays come from their CSV files when present."""
    path = os.fspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, "report.json")
    document = json.loads(_ctrlbench.read_report(path))
    folder = os.path.dirname(os.path.abspath(path))
    runs = []
    for entry in document["runs"]:
        runs.append(Run(entry, csv_file=_timeseries_file(folder, entry.get("timeseries"))))
    return Report(document, runs)
