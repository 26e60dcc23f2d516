"""A tuning made in memory: the tuned.json document ``ctrlbench tune`` writes, its tables and
the files of its folder."""
import json
import os

from . import _ctrlbench
from ._report import _data_frame


class Tuning:
    """The result of ``tune``: ``json`` is the tuned.json document (docs/tuning.md), ``timing``
    the wall time of each job (tuning-timing.json)."""

    def __init__(self, document, timing):
        self.json = document
        self.timing = timing

    @property
    def sections(self):
        """The ids of the tuning's sections, in the suite's order."""
        return [section["id"] for section in self.json["sections"]]

    def params(self, controller, section=None):
        """The tuned gains of ``controller`` in ``section`` (the only one by default), as the
        run's "params" ``ctrlbench run --params`` gives it."""
        chosen = self._section(section)
        for entry in chosen["controllers"]:
            if entry["type"] == controller:
                return dict(entry["params"])
        tuned = [entry["type"] for entry in chosen["controllers"]]
        raise KeyError(f"{controller!r} is not tuned in section {chosen['id']!r}; "
                       f"allowed: {', '.join(tuned)}")

    def table(self, section=None):
        """The held-out comparison ``ctrlbench table tuned.json`` prints for ``section`` (the
        only one by default): a row with the tuned and a row with the default gains of each
        controller. A pandas DataFrame when pandas is installed, otherwise a dict of column
        lists."""
        text = json.dumps(self.json, allow_nan=False)
        return _data_frame(_ctrlbench.tuning_table(text, "" if section is None else section))

    def save(self, directory, force=False):
        """Writes the folder ``ctrlbench tune --out DIR`` writes for a whole tuning (tuned.json,
        tuning-timing.json, comparison.md, index.html, the fronts' figures), atomically and with
        the folder locked; an earlier tuned.json is replaced only with ``force=True``. Returns the
        path of tuned.json."""
        directory = os.fspath(directory)
        _ctrlbench.save_tuning(json.dumps(self.json, allow_nan=False),
                               json.dumps(self.timing, allow_nan=False), directory, bool(force))
        return os.path.join(directory, "tuned.json")

    def _section(self, section):
        sections = self.json["sections"]
        if section is None:
            if len(sections) != 1:
                raise KeyError(f"the tuning has {len(sections)} sections; name one of "
                               f"{', '.join(self.sections)}")
            return sections[0]
        for candidate in sections:
            if candidate["id"] == section:
                return candidate
        raise KeyError(f"{section!r} is not a section of the tuning; allowed: "
                       f"{', '.join(self.sections)}")

    def __repr__(self):
        return (f"<ctrlbench.Tuning {self.json['suite']['name']}: "
                f"{len(self.json['sections'])} sections>")


def tune(suite_handle, jobs, sections, controllers, replicates):
    """The library's tuning of a loaded suite (see ctrlbench.tune)."""
    text, timing = _ctrlbench.tune_suite(suite_handle, jobs, sections, controllers, replicates)
    return Tuning(json.loads(text), json.loads(timing))
