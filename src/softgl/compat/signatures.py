"""What help() shows for a softgl.GL function: PyOpenGL's signature (its argument names, no
`ctx`) and a first docstring line naming the GL 2.1 spec section that defines the command."""
from __future__ import annotations

import inspect
import re

# PyOpenGL 3.1.10's argument names where softgl's implementation names them otherwise (or
# takes *args); tests/compat/test_signatures.py checks every name against PyOpenGL's wrappers.
_XYZW = ("x", "y", "z", "w")
PYOPENGL_NAMES = {
    "glCallLists": ("lists",), "glClearDepthf": ("d",), "glDepthRange": ("n", "f"),
    "glEnableClientState": ("array",), "glDisableClientState": ("array",),
    "glDrawBuffer": ("buf",), "glReadBuffer": ("src",), "glRenderMode": ("newMode",),
    "glFrustum": ("left", "right", "bottom", "top", "zNear", "zFar"),
    "glOrtho": ("left", "right", "bottom", "top", "zNear", "zFar"),
    "glMaterial": ("faces", "constant"),
    "glReadPixels": ("x", "y", "width", "height", "format", "type", "array", "outputType"),
    **{f"glGet{t}{v}": ("pname", "data") for t in ("Boolean", "Double", "Float", "Integer") for v in ("", "v")},
    **{f"gl{cmd}{n}{t}": _XYZW[:n] for cmd, sizes in (("RasterPos", (2, 3, 4)), ("WindowPos", (2, 3)))
       for n in sizes for t in "dfis"},
    **{f"gl{cmd}{n}{t}v": ("v",) for cmd, sizes in (("RasterPos", (2, 3, 4)), ("WindowPos", (2, 3)))
       for n in sizes for t in "dfis"},
}

# GL 2.1 sections, by command name (first match wins).
_SECTIONS = [
    (r"glGetError$", "2.5"), (r"gl(Begin|End)$", "2.6.1"), (r"glEdgeFlag", "2.6.2"),
    (r"gl(Vertex|Normal|Color|TexCoord)(\d\w*)?$", "2.7"),
    (r"gl\w*Pointer|glArrayElement|glDrawArrays|glDrawElements|gl(En|Dis)ableClientState", "2.8"),
    (r"glRect", "2.10"), (r"gl(Viewport|DepthRange)", "2.11.1"),
    (r"gl(MatrixMode|Load|Mult|Rotate|Translate|Scale|Frustum|Ortho|PushMatrix|PopMatrix)", "2.11.2"),
    (r"gl(RasterPos|WindowPos)", "2.13"), (r"glGet(Light|Material)", "6.1.3"),
    (r"gl(Light|Material)", "2.14.2"), (r"glColorMaterial", "2.14.3"), (r"glShadeModel", "2.14.7"),
    (r"glPointSize", "3.3"), (r"glLineWidth", "3.4"), (r"gl(CullFace|FrontFace)", "3.5.1"),
    (r"glPolygonMode", "3.5.4"), (r"glPixelStore", "3.6.1"), (r"glBitmap", "3.7"),
    (r"glDepthFunc", "4.1.6"), (r"glDrawBuffer", "4.2.1"), (r"gl(ColorMask|DepthMask)", "4.2.2"),
    (r"glClear", "4.2.3"), (r"gl(ReadPixels|ReadBuffer)", "4.3.2"),
    (r"gl(FeedbackBuffer|PassThrough|RenderMode)", "5.3"),
    (r"gl(NewList|EndList|CallList|GenLists|DeleteLists|IsList|ListBase)", "5.4"),
    (r"gl(Flush|Finish)", "5.5"), (r"glHint", "5.6"),
    (r"gl(Enable|Disable|IsEnabled|Get(Boolean|Double|Float|Integer))", "6.1.1"),
    (r"glGetString|glInitGl\d\dVERSION", "6.1.11"), (r"gl(Push|Pop)(Client)?Attrib", "6.1.14"),
]


def spec_section(name: str) -> str | None:
    for pattern, section in _SECTIONS:
        if re.match(pattern, name):
            return section
    return None


def _parameters(func) -> list[inspect.Parameter]:
    """func's parameters as PyOpenGL names them: no ctx, no *_ignored surplus catcher."""
    target = getattr(func, "__wrapped_command__", None)
    params = list(inspect.signature(target or func).parameters.values())[1 if target else 0:]
    named = PYOPENGL_NAMES.get(func.__name__)
    if named is None:
        return [p for p in params if not (p.kind is p.VAR_POSITIONAL and p.name.startswith("_"))]
    fixed = [p for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    out = []
    for i, name in enumerate(named):
        default = fixed[i].default if i < len(fixed) and len(fixed) == len(named) else inspect.Parameter.empty
        out.append(inspect.Parameter(name, inspect.Parameter.POSITIONAL_OR_KEYWORD, default=default))
    rest = [p for p in params if p.kind is p.VAR_POSITIONAL and not p.name.startswith("_")]
    return out + rest


def present(func) -> None:
    """Give `func` PyOpenGL's signature and a first docstring line citing its spec section."""
    name = func.__name__
    signature = inspect.Signature(_parameters(func))
    func.__signature__ = signature
    doc = inspect.getdoc(func) or ""
    first = doc.splitlines()[0] if doc else ""
    section = spec_section(name)
    if first.startswith(name + "(") and "section" in first or section is None:
        return
    args = ", ".join(p.name if p.kind is not p.VAR_POSITIONAL else "*" + p.name
                     for p in signature.parameters.values())
    line = f"{name}({args}): GL 2.1 section {section}."
    func.__doc__ = f"{line}\n\n{doc}" if doc else line
