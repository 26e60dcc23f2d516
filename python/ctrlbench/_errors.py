"""The exception a bad suite, run or report raises."""


class SuiteError(ValueError):
    """Bad input: a suite, a run or a report that ctrlbench refuses.

    ``str(error)`` is the command line's message, ``FILE:LINE: JSON.PATH: problem; allowed: ...``;
    its parts are attributes:

    - ``file``: the file (``"<dict>"`` for a suite given as a dict, ``None`` when none applies);
    - ``line``: the line in the file, from 1 (``None`` when unknown, as for a dict);
    - ``path``: the JSON path of the offending member, such as ``runs[0].controller.params.Ts``;
    - ``detail``: the problem and what is allowed, without the location.
    """

    def __init__(self, message, file=None, line=None, path=None, detail=None):
        super().__init__(message)
        self.file = file or None
        self.line = line
        self.path = path or None
        self.detail = detail if detail is not None else message
