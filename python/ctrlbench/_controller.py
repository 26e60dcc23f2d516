"""Controllers written in Python: the base class, its parameters, and registration by name.

A subclass declares its parameters once; ctrlbench validates a run's values against them,
fills the defaults and expands per-joint values exactly as for a built-in law, then calls
``configure`` with the resolved values and the nominal model, and ``compute`` at every
evaluation of the law (every Runge-Kutta stage in continuous mode, once per control period in
sampled-data mode). Registered, it runs in every suite, sweep and timing like a built-in, from
Python (the ``ctrlbench`` command does not embed Python).
"""

import collections
import inspect
import json

import numpy as np

from . import _ctrlbench

Reference = collections.namedtuple("Reference", ["qd", "dqd", "ddqd"])
Reference.__doc__ = """The reference at one instant: position qd [rad], velocity dqd [rad/s] and
acceleration ddqd [rad/s^2], one entry per joint."""


class Parameter:
    """Declarations of a controller's parameters, for ``Controller.parameters``.

    Bounds: ``greater_than`` or ``at_least`` (lower), ``less_than`` or ``at_most`` (upper).
    """

    @staticmethod
    def _declare(kind, name, default, unit, description, bounds, **extra):
        entry = {"name": name, "kind": kind, "default": default, "unit": unit,
                 "description": description}
        entry.update({key: value for key, value in bounds.items() if value is not None})
        entry.update(extra)
        return entry

    @staticmethod
    def number(name, default, *, unit="", description="", greater_than=None, at_least=None,
               less_than=None, at_most=None):
        """A real number."""
        return Parameter._declare("number", name, float(default), unit, description,
                                  dict(greater_than=greater_than, at_least=at_least,
                                       less_than=less_than, at_most=at_most))

    @staticmethod
    def joint_vector(name, default, *, unit="", description="", greater_than=None,
                     at_least=None, less_than=None, at_most=None):
        """One number per joint; a single number (the default, or a run's value) is used for
        every joint. ``configure`` receives the list."""
        value = [float(x) for x in default] if isinstance(default, (list, tuple)) else float(default)
        return Parameter._declare("joint_vector", name, value, unit, description,
                                  dict(greater_than=greater_than, at_least=at_least,
                                       less_than=less_than, at_most=at_most))

    @staticmethod
    def number_list(name, default, *, unit="", description="", greater_than=None,
                    at_least=None, less_than=None, at_most=None):
        """A list of numbers of any length."""
        return Parameter._declare("number_list", name, [float(x) for x in default], unit,
                                  description,
                                  dict(greater_than=greater_than, at_least=at_least,
                                       less_than=less_than, at_most=at_most))

    @staticmethod
    def integer(name, default, *, description="", greater_than=None, at_least=None,
                less_than=None, at_most=None):
        """An integer."""
        return Parameter._declare("integer", name, int(default), "", description,
                                  dict(greater_than=greater_than, at_least=at_least,
                                       less_than=less_than, at_most=at_most))

    @staticmethod
    def boolean(name, default, *, description=""):
        """True or false."""
        return Parameter._declare("boolean", name, bool(default), "", description, {})

    @staticmethod
    def choice(name, default, choices, *, description=""):
        """One of a list of strings."""
        return Parameter._declare("choice", name, str(default), "", description, {},
                                  choices=[str(c) for c in choices])


class Controller:
    """Base class of a controller written in Python.

    Class attributes:

    - ``name``: the name suites use (``"controller": {"type": name}``);
    - ``summary``: one line for ``ctrlbench.controllers()``;
    - ``parameters``: a list of ``Parameter.*`` declarations.

    Set in ``configure`` when the law has internal continuous states (integrated by the
    simulator with the plant's):

    - ``state_names``: one name per state; ``initial_state()`` gives their values at t = 0;
    - ``signal_names``: internal signals logged at every log sample, from ``signals()``.

    ``torque_limit`` holds the actuator limit the run declares (an array, or None), the only
    design data besides the nominal model; the true plant is never visible.

    ``compute`` receives copies (q, dq, the reference and the state are new arrays at every
    call, so an object may keep them) and returns ``(u, state_derivative)``, or ``u`` alone for
    a law without states. An exception it raises ends that run as an ``error`` run with the
    traceback; the other runs go on.
    """

    name = None
    summary = ""
    parameters = []
    state_names = []
    signal_names = []
    torque_limit = None

    def configure(self, params, model):
        """Reads the resolved parameters (a dict, every declared name present) and keeps what
        it needs of ``model`` (a ``NominalModel``)."""

    def initial_state(self):
        """The internal state at t = 0, one entry per ``state_names`` entry."""
        return np.zeros(len(self.state_names))

    def compute(self, t, q, dq, reference, state):
        """The control law: ``(u, state_derivative)``; see the class documentation."""
        raise NotImplementedError(f"{type(self).__name__} does not define compute()")

    def signals(self, t, q, dq, reference, state):
        """Internal signals at a log sample, one entry per ``signal_names`` entry."""
        return np.zeros(len(self.signal_names))


def register(controller_class):
    """Registers a ``Controller`` subclass under its ``name``; returns the class, so it also
    works as a decorator. Registering a name again (a notebook cell run twice) replaces the
    earlier Python class; a built-in's or a plugin's name is refused."""
    if not (inspect.isclass(controller_class) and issubclass(controller_class, Controller)):
        raise TypeError("register() takes a subclass of ctrlbench.Controller")
    name = controller_class.name
    if not isinstance(name, str) or not name:
        raise ValueError(f"{controller_class.__name__}.name must be the controller's name, "
                         "a non-empty string")
    summary = controller_class.summary or (inspect.getdoc(controller_class) or "").split("\n")[0]
    _ctrlbench.register_controller(controller_class, name, summary,
                                   json.dumps(list(controller_class.parameters), allow_nan=False))
    _python_classes[name] = controller_class
    return controller_class


# Name -> class of the Python controllers registered in this process, for reports' provenance.
_python_classes = {}
