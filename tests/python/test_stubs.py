"""The type stubs editors read (armcap.pyi) name what the module holds: every public function,
class, method and property, each function with the module's parameters in the module's order."""

import ast

import pytest

from conftest import ROOT

STUBS = ast.parse((ROOT / "src" / "python" / "armcap.pyi").read_text())


def stub_parameters(node):
    """A stub's parameters: (name, keyword-only) in order, without self."""
    a = node.args
    names = [(p.arg, False) for p in a.posonlyargs + a.args if p.arg != "self"]
    return names + [(p.arg, True) for p in a.kwonlyargs]


def runtime_parameters(function):
    """The parameters of pybind11's signature line, "name(a: object, *, b: object = 1) -> x",
    which reads as a Python definition."""
    line = function.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1:line.rindex(") ->")]
    return stub_parameters(ast.parse(f"def f({inside}): pass").body[0])


def stub_functions(body):
    return {n.name: n for n in body if isinstance(n, ast.FunctionDef)}


STUB_CLASSES = {n.name: n for n in STUBS.body if isinstance(n, ast.ClassDef)}


def test_every_public_name_has_a_stub(armcap):
    public = {n for n in dir(armcap) if not n.startswith("_")}
    stubbed = set(stub_functions(STUBS.body)) | set(STUB_CLASSES)
    assert public == stubbed


@pytest.mark.parametrize("name", sorted(stub_functions(STUBS.body)))
def test_a_functions_stub_has_its_parameters(armcap, name):
    assert stub_parameters(stub_functions(STUBS.body)[name]) == \
        runtime_parameters(getattr(armcap, name))


@pytest.mark.parametrize("cls", ["Robot", "Task", "Sweep"])
def test_a_classs_stub_has_its_members(armcap, cls):
    runtime = getattr(armcap, cls)
    members = {n for n in dir(runtime) if not n.startswith("_")}
    stubs = stub_functions(STUB_CLASSES[cls].body)
    assert members == {n for n in stubs if not n.startswith("_")}
    for name, node in stubs.items():
        if name.startswith("_") or isinstance(getattr(runtime, name), property):
            continue
        assert stub_parameters(node) == runtime_parameters(getattr(runtime, name)), name
