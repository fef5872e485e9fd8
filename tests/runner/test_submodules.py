"""``OpenGL.*`` submodules during a ``softgl run``, checked against the real PyOpenGL 3.1.10:
the modules softgl answers exist there, an extension's availability test has PyOpenGL's
name, and the names an extension module resolves have PyOpenGL's values."""
from __future__ import annotations

import importlib
import importlib.util
from pathlib import Path

import pytest

import softgl.commands.run  # noqa: F401  (registers the subcommand)
from softgl.cli import main
from softgl.runner import RunOptions, run_program
from softgl.runner import submodules

EXTENSIONS = ("GL.ARB.vertex_buffer_object", "GL.ARB.multitexture", "GL.EXT.framebuffer_object",
              "GL.ARB.texture_env_combine", "GL.EXT.blend_color", "GL.ARB.point_parameters")

RESOLVED = sorted(submodules.MODULE_ALIASES) + [f"OpenGL.GL.VERSION.{v}" for v in submodules.GL_VERSIONS] + [
    f"OpenGL.raw.GL.VERSION.{v}" for v in submodules.GL_VERSIONS] + [f"OpenGL.{e}" for e in EXTENSIONS]


def _run(tmp_path: Path, code: str) -> dict:
    program = tmp_path / "uses_submodules.py"
    program.write_text(code)
    import builtins

    builtins.RESULT = result = {}
    try:
        run_program(RunOptions(program, out=tmp_path / "frames"))
    finally:
        del builtins.RESULT
    return result


@pytest.mark.parametrize("name", sorted([*submodules.MODULE_ALIASES, *submodules.NOT_IMPLEMENTED,
                                         *submodules.PACKAGES]))
def test_every_module_named_exists_in_pyopengl(name: str) -> None:
    assert importlib.util.find_spec(name) is not None


def test_resolved_modules_import_and_have_pyopengls_names(tmp_path: Path) -> None:
    code = "import importlib\n" + "".join(
        f"RESULT[{n!r}] = {{k: getattr(m, k) for k in dir(m) if k.startswith(('GL_', 'glInit', 'GLUT_'))}} "
        f"if (m := importlib.import_module({n!r})) else None\n" for n in RESOLVED)
    ours = _run(tmp_path, code)
    for name in RESOLVED:
        real = importlib.import_module(name)
        mine = ours[name]
        for key, value in mine.items():
            if isinstance(getattr(real, key, None), int):  # enums (GLUT fonts are pointers)
                assert int(value) == int(getattr(real, key)), f"{name}.{key}"
        if ".ARB." in name or ".EXT." in name:
            vendor, extension = name.split(".")[-2:]
            init = submodules.init_function_name(extension, vendor)
            assert hasattr(real, init), f"PyOpenGL's {name} has no {init}"
            assert mine[init]() is False  # softgl implements no extension
            # every enum of PyOpenGL's module that softgl has under its core name resolves, same value
            probe = _run(tmp_path, f"import {name} as m\nRESULT.update({{k: getattr(m, k, None) for k in "
                                   f"{[k for k in dir(real) if k.startswith('GL_')]!r}}})\n")  # (GL_ also names ctypes types)
            import softgl.GL as sgl

            for key, value in probe.items():
                core = key[:-len(vendor)].rstrip("_") if key.endswith(vendor) else key
                if isinstance(getattr(real, key), int) and (hasattr(sgl, core) or hasattr(sgl, key)):
                    assert value is not None and int(value) == int(getattr(real, key)), f"{name}.{key}"


def test_extension_functions_are_the_core_null_functions(tmp_path: Path) -> None:
    r = _run(tmp_path, "from OpenGL.GL.ARB.vertex_buffer_object import glGenBuffersARB, glInitVertexBufferObjectARB\n"
                       "from OpenGL.GL import glGenBuffers\n"
                       "RESULT.update(same=glGenBuffersARB is glGenBuffers, probe=bool(glGenBuffersARB), "
                       "available=glInitVertexBufferObjectARB())\n")
    assert r == {"same": True, "probe": False, "available": False}


def test_extension_queries(tmp_path: Path) -> None:
    from OpenGL import extensions as real

    assert all(callable(getattr(real, name)) for name in submodules.EXTENSIONS_MODULE)  # PyOpenGL's names
    r = _run(tmp_path, "from OpenGL.extensions import alternate, hasGLExtension\n"
                       "from OpenGL.GL import glBegin, glGenBuffers\n"
                       "from OpenGL.GL.ARB.vertex_buffer_object import glGenBuffersARB\n"
                       "gen = alternate('glGenBuffers', glGenBuffers, glGenBuffersARB)\n"
                       "begin = alternate(glGenBuffers, glBegin)\n"
                       "RESULT.update(has=hasGLExtension('GL_ARB_vertex_buffer_object'), gen=gen is glGenBuffers, "
                       "usable=bool(gen), begin=begin is glBegin)\n")
    assert r == {"has": False, "gen": True, "usable": False, "begin": True}


@pytest.mark.parametrize("statement,line", [
    ("from OpenGL.GL import shaders", "OpenGL.GL.shaders is not implemented by softgl (GLSL shaders: "
                                      "compileShader, compileProgram)"),
    ("from OpenGL.arrays import vbo", "OpenGL.arrays.vbo is not implemented by softgl (vertex buffer objects "
                                      "(vbo.VBO); vertex arrays from numpy arrays work)"),
    ("import OpenGL.GL.framebufferobjects", "OpenGL.GL.framebufferobjects is not implemented by softgl "
                                            "(framebuffer objects)"),
    ("from OpenGL.GL.VERSION.GL_3_0 import *", "OpenGL.GL.VERSION.GL_3_0 is not implemented by softgl (softgl "
                                               "implements OpenGL up to 2.1)"),
])
def test_unimplemented_module_is_one_line_naming_it_and_the_program_line(tmp_path, capsys, statement, line) -> None:
    program = tmp_path / "prog.py"
    program.write_text(f"from OpenGL.GL import *\n{statement}\n")
    assert main(["run", "--headless", "--out", str(tmp_path / "f"), str(program)]) == 1
    assert capsys.readouterr().err.splitlines() == [f'  File "{program}", line 2, in <module>', f"    {statement}",
                                                    f"softgl run: error: {line}"]


def test_a_name_a_module_lacks_is_pythons_cannot_import_name(tmp_path) -> None:
    r = _run(tmp_path, "try:\n    from OpenGL.GL import glNoSuchFunction\nexcept ImportError as exc:\n"
                       "    RESULT['error'] = str(exc)\n")
    assert r["error"].startswith("cannot import name 'glNoSuchFunction' from 'OpenGL.GL'")


def test_unimplemented_module_is_an_import_error_programs_can_catch(tmp_path) -> None:
    r = _run(tmp_path, "try:\n    from OpenGL.arrays import vbo\nexcept ImportError as exc:\n"
                       "    RESULT['error'] = type(exc).__mro__[1].__name__, str(exc)\n")
    assert r["error"][0] == "ImportError" and r["error"][1].startswith("OpenGL.arrays.vbo is not implemented")
