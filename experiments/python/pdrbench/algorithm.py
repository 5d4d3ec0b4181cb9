"""pdrbench.Algorithm: a registered algorithm with its settings, as a scikit-learn estimator holds them.

The settings are kept as given (so sklearn.base.clone and pickle reproduce the object exactly);
they are checked by the engine when set and applied by run(), after the recording's format, as
`--set` is on the command line.
"""
import os

from . import _core

_KEYS = {}  # algorithm id -> its parameter keys, from the registry


def _keys(algorithm):
    if not _KEYS:
        _KEYS.update({a["id"]: list(a["parameters"]) for a in _core.algorithms()})
    if algorithm not in _KEYS:
        _core._configured_parameters(algorithm)  # raises the registry's own "unknown algorithm" message
    return _KEYS[algorithm]


def _dotted(algorithm, name):
    """The parameter key `name` stands for: a key as it is, or with "_" for "." (stance_threshold)."""
    keys = _keys(algorithm)
    if name in keys:
        return name
    matches = [k for k in keys if k.replace(".", "_") == name]
    if len(matches) == 1:
        return matches[0]
    raise ValueError(f"{algorithm} has no parameter {name!r} (its keys: {', '.join(keys)}; '_' may stand for '.')")


class Algorithm:
    """A registered algorithm and its parameters in field units.

    Algorithm("15IEZ+ZARU+RTS", stance_threshold=1e5) or Algorithm("9IEZ", **{"madgwick.beta": 0.05});
    a key may be dotted or use "_" for ".". run(recording) runs it as pdrbench.run does. The object
    follows scikit-learn's estimator protocol (get_params / set_params, so sklearn.base.clone works)
    and pickles, so a grid search or a multiprocessing pool can use it.
    """

    def __init__(self, algorithm, params_file=None, **params):
        self.algorithm = algorithm
        self.params_file = params_file
        self._given = {}
        self._check(params)
        self._given = dict(params)

    def _check(self, params):
        if not isinstance(self.algorithm, str):
            raise TypeError(f"algorithm must be a registered id (str), got {type(self.algorithm).__name__}")
        if self.params_file is not None and not isinstance(self.params_file, (str, os.PathLike)):
            raise TypeError("params_file takes a path to a parameter file (str or os.PathLike) or None, "
                            f"got {type(self.params_file).__name__}")
        dotted = {_dotted(self.algorithm, k): v for k, v in {**self._given, **params}.items()}
        _core._configured_parameters(self.algorithm, dotted)  # ValueError / TypeError as run() raises them
        return dotted

    def _settings(self):
        return {_dotted(self.algorithm, k): v for k, v in self._given.items()}

    def get_params(self, deep=True):
        """The constructor's arguments: algorithm, params_file and each parameter as given."""
        return {"algorithm": self.algorithm, "params_file": self.params_file, **self._given}

    def set_params(self, **params):
        """Changes the algorithm, the parameter file or parameters (checked first); returns self."""
        algorithm = params.pop("algorithm", self.algorithm)
        params_file = params.pop("params_file", self.params_file)
        previous = self.algorithm, self.params_file
        self.algorithm, self.params_file = algorithm, params_file
        try:
            self._check(params)
        except Exception:
            self.algorithm, self.params_file = previous
            raise
        self._given.update(params)
        return self

    @property
    def parameters(self):
        """Every parameter with its value before any recording's format (str, bool, int, float)."""
        return _core._configured_parameters(self.algorithm, self._settings())

    def run(self, recording):
        """Runs on `recording` (a pdrbench.Recording) and returns its pdrbench.Result."""
        return _core.run(self.algorithm, recording, params_file=self.params_file, params=self._settings())

    def __eq__(self, other):
        return isinstance(other, Algorithm) and self.get_params() == other.get_params()

    __hash__ = None  # mutable through set_params

    def __repr__(self):
        args = [repr(self.algorithm)]
        if self.params_file is not None:
            args.append(f"params_file={self.params_file!r}")
        for k, v in self._given.items():
            args.append(f"{k}={v!r}" if k.isidentifier() else f"**{{{k!r}: {v!r}}}")
        return f"pdrbench.Algorithm({', '.join(args)})"
