"""The type stubs against the module: the same public names, and every function's parameters
(names, kinds, defaults) as the bindings declare them in help()."""
import ast
import inspect
from pathlib import Path

import pytest

import pdrbench
from pdrbench import algorithm as algorithm_module

PACKAGE = Path(pdrbench.__file__).parent
TYPED_DICTS = {"ParameterInfo", "AlgorithmInfo"}  # dicts at run time: typing only


def stub(name):
    return ast.parse((PACKAGE / name).read_text())


def parameters(args):
    """(name, kind, default) of an ast.arguments, self dropped; defaults as values (or their text)."""
    def value(node):
        if node is None:
            return inspect.Parameter.empty
        try:
            return ast.literal_eval(node)
        except ValueError:
            return ast.unparse(node)

    positional = args.posonlyargs + args.args
    defaults = [None] * (len(positional) - len(args.defaults)) + list(args.defaults)
    out = [(a.arg, "positional", value(d)) for a, d in zip(positional, defaults)]
    out += [(a.arg, "keyword", value(d)) for a, d in zip(args.kwonlyargs, args.kw_defaults)]
    if args.vararg:
        out.append((args.vararg.arg, "*", inspect.Parameter.empty))
    if args.kwarg:
        out.append((args.kwarg.arg, "**", inspect.Parameter.empty))
    return [p for p in out if p[0] != "self"]


def runtime_parameters(function):
    """The same of a bound function, from pybind11's signature line in its docstring (what help()
    shows), or of a Python function from inspect."""
    try:
        signature = inspect.signature(function)
    except ValueError:  # a pybind11 builtin: its first docstring line is the signature
        line = function.__doc__.splitlines()[0]
        return parameters(ast.parse(f"def {line}: pass").body[0].args)
    kinds = {inspect.Parameter.KEYWORD_ONLY: "keyword", inspect.Parameter.VAR_POSITIONAL: "*",
             inspect.Parameter.VAR_KEYWORD: "**"}
    return [(p.name, kinds.get(p.kind, "positional"), p.default) for p in signature.parameters.values()
            if p.name != "self"]


def members(node):
    """Functions and annotated attributes of a stub class or module, by name."""
    out = {}
    for item in node.body:
        if isinstance(item, ast.FunctionDef):
            out[item.name] = item
        elif isinstance(item, ast.AnnAssign):
            out[item.target.id] = item
    return out


def check_function(stub_function, runtime_function, where):
    assert parameters(stub_function.args) == runtime_parameters(runtime_function), where


def check_class(stub_class, runtime_class):
    declared = members(stub_class)
    public = {n for n in dir(runtime_class) if not n.startswith("_")}
    assert {n for n in declared if not n.startswith("_")} == public, runtime_class.__name__
    for name, item in declared.items():
        attribute = inspect.getattr_static(runtime_class, name)
        is_property = isinstance(attribute, property) or type(attribute).__name__ == "property"
        if isinstance(item, ast.FunctionDef) and not any(getattr(d, "id", None) == "property" for d in item.decorator_list):
            assert not is_property, f"{runtime_class.__name__}.{name} is a property at run time"
            check_function(item, getattr(runtime_class, name), f"{runtime_class.__name__}.{name}")


def test_the_package_stub_matches_the_module():
    tree = stub("__init__.pyi")
    declared = members(tree)
    classes = {c.name: c for c in tree.body if isinstance(c, ast.ClassDef)}
    imported = {a.asname or a.name for i in tree.body if isinstance(i, ast.ImportFrom) and i.level == 1 for a in i.names}
    assert set(pdrbench.__all__) == (set(classes) - TYPED_DICTS) | {n for n in declared if n != "__version__"} | imported
    for name, item in classes.items():
        if name not in TYPED_DICTS:
            check_class(item, getattr(pdrbench, name))
    for name, item in declared.items():
        if isinstance(item, ast.FunctionDef):
            check_function(item, getattr(pdrbench, name), name)


def test_the_algorithm_stub_matches_its_class():
    (cls,) = [c for c in stub("algorithm.pyi").body if isinstance(c, ast.ClassDef)]
    assert cls.name == "Algorithm"
    declared = members(cls)
    assert parameters(declared["__init__"].args) == runtime_parameters(algorithm_module.Algorithm.__init__)
    for name in ("get_params", "set_params", "run"):
        check_function(declared[name], getattr(algorithm_module.Algorithm, name), name)


def test_the_stats_stub_matches_its_functions():
    declared = members(stub("stats.pyi"))
    assert set(declared) == set(pdrbench.stats.__all__)
    for name, item in declared.items():
        check_function(item, getattr(pdrbench.stats, name), name)


@pytest.mark.parametrize("name", ["Recording", "Result", "TrajectoryTruth", "FootstepTruth", "ClosedLoopTruth",
                                  "LengthTruth"])
def test_every_class_has_a_docstring_and_a_repr(name):
    cls = getattr(pdrbench, name)
    assert cls.__doc__ and "__repr__" in cls.__dict__
    assert "*args" not in cls.__init__.__doc__  # help() shows a real __init__, not pybind's generic one


@pytest.mark.parametrize("name", ["Result", "TrajectoryTruth", "FootstepTruth", "ClosedLoopTruth", "LengthTruth"])
def test_classes_made_by_the_module_say_so(name):
    cls = getattr(pdrbench, name)
    assert "Made by" in cls.__init__.__doc__
    with pytest.raises(TypeError, match="not constructed directly"):
        cls()
