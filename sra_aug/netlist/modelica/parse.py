"""Modelica source -> pymoca class trees with source positions, one file or a package folder.

pymoca's ANTLR grammar parses the text. Its AST keeps no positions, so the parse-tree walk is
run here with pymoca's own listener (the steps of ``pymoca.parser.parse``, without its on-disk
parse cache) and afterwards every AST node the listener built is mapped to the position of the
parse-tree context it came from. A syntax error is an InputError at its line and column.

Before the parser runs, the cost of a source is bounded (:func:`scan`: its size, its number of
tokens, the nesting of its brackets), and the walk checks what pymoca's grammar leaves out
(the name after ``end``, tokens after the last class, an element modified twice).
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from pathlib import Path

from sra_aug.errors import InputError, file_pos, os_input_error
from sra_aug.netlist.model import SourcePos

#: Larger sources are refused before parsing (the ANTLR parse tree costs about 1 kB a token).
MAX_SOURCE_BYTES = 2 * 1024 * 1024
#: A package folder holds at most this many files (and this much source in all).
MAX_FILES = 200
#: Most tokens of a source (all files of a package together): pymoca's parser reads about
#: 3 000 a second here, so this bounds a parse at half a minute (the vehicle's augmented export,
#: the largest model written by sra, has 48 000). Counted before parsing, by a regular expression.
MAX_TOKENS = 100_000
#: Deepest nesting of brackets ``( [ {``: the parser recurses (and looks ahead) through each level,
#: its cost grows with the square of the depth; MSL sources nest fewer than ten.
MAX_NESTING = 64

#: A token as the pre-scan counts it: a comment, a string, a quoted identifier, a name, a number
#: or one other character (an upper bound of the parser's tokens: ``<=`` counts as two).
_SCAN = re.compile(r"//[^\n]*|/\*.*?\*/|\"(?:[^\"\\]|\\.)*\"|'(?:[^'\\]|\\.)*'|[A-Za-z_][A-Za-z0-9_]*"
                   r"|\d+\.?\d*(?:[eE][-+]?\d+)?|[(\[{]|[)\]}]|\S", re.S)
_OPEN, _CLOSE = "([{", ")]}"
#: A lone opening character: the comment, string or quoted identifier it opens is not closed.
_UNTERMINATED = {'"': "string", "'": "quoted identifier", "/": "comment"}


@dataclass
class ParsedFile:
    """One parsed source file: its classes (pymoca ``Class`` by full name) and node positions."""

    file: str
    classes: dict[str, object]
    positions: dict[int, tuple[int, int]] = field(default_factory=dict)
    conditional: frozenset[int] = frozenset()  # ids of declarations with an `if` condition
    keep: object = None  # the listener: node ids in ``positions`` stay valid while it lives
    text: str = ""  # the source text (the digest of a generated class is checked on it)
    #: named arguments of function calls, which pymoca's AST drops: id(call) -> [(name, value)]
    named: dict[int, list[tuple[str, object]]] = field(default_factory=dict)
    tokens: int = 0  # the tokens the pre-scan counted (:func:`scan`)

    def pos(self, node: object, fallback: object = None) -> SourcePos:
        """Position of a node, else of ``fallback``, else the file's first line."""
        for n in (node, fallback):
            found = self.positions.get(id(n)) if n is not None else None
            if found is not None:
                return SourcePos(file=self.file, line=found[0], col=found[1])
        return SourcePos(file=self.file, line=1, col=1)


def _named_arguments(call, built: dict) -> list[tuple[str, object]]:
    """``f(a, b=1, c=x)``: the named arguments (name, AST of the value) of a function call's
    parse tree, which the AST pymoca builds leaves out (it keeps positional ones only)."""
    args = call.function_call_args().function_arguments()  # grammar B.2.7.8-11 (pymoca's Modelica.g4)
    named = args.named_arguments() if args is not None else None
    out = []
    for na in named.named_argument() if named is not None else ():
        value = na.function_argument()
        expr = value.expression() if hasattr(value, "expression") else None
        out.append((na.IDENT().getText(), built.get(expr) if expr is not None else value))
    return out


def _walk_classes(prefix: str, cls, out: dict[str, object]) -> None:
    for name, child in cls.classes.items():
        full = f"{prefix}.{name}" if prefix else name
        out[full] = child
        _walk_classes(full, child, out)


def _position(text: str, offset: int, file: str) -> SourcePos:
    line = text.count("\n", 0, offset) + 1
    return SourcePos(file=file, line=line, col=offset - (text.rfind("\n", 0, offset) + 1) + 1)


def scan(text: str, file: str, budget: int | None = None) -> int:
    """The number of tokens of a source text, checked before it is parsed: at most ``budget``
    (what :data:`MAX_TOKENS` leaves after the files read already) and brackets nested at most
    :data:`MAX_NESTING` deep; either is a located InputError. Cost: one regular-expression pass."""
    budget = MAX_TOKENS if budget is None else budget
    count = depth = 0
    for m in _SCAN.finditer(text):
        count += 1
        if count > budget:
            raise InputError(f"Modelica source of more than {MAX_TOKENS} tokens (sra reads models up to that size)",
                             _position(text, m.start(), file))
        c = m.group()
        if c in _UNTERMINATED and (c != "/" or text.startswith("/*", m.start())):
            raise InputError(f"syntax error: unterminated {_UNTERMINATED[c]}", _position(text, m.start(), file))
        if c in _OPEN:
            depth += 1
            if depth > MAX_NESTING:
                raise InputError(f"brackets nested more than {MAX_NESTING} deep", _position(text, m.start(), file))
        elif c in _CLOSE:
            depth = max(depth - 1, 0)
    return count


def _modified_once(mod, positions: dict[int, tuple[int, int]], file: str) -> None:
    """MLS 7.2.4: one modification may not modify an element twice (``j(J=1, J=2)``)."""
    from sra_aug.netlist.modelica.expressions import Unsupported, dotted

    seen = set()
    for arg in mod.arguments:
        em = arg.value
        if type(em).__name__ != "ElementModification":
            continue
        try:
            name = dotted(em.component)
        except Unsupported:
            continue  # a subscripted name: refused where it is read
        if name in seen:
            line, col = positions.get(id(arg), positions.get(id(em), (1, 1)))
            raise InputError(f"{name!r} is modified twice in one modification", SourcePos(file=file, line=line, col=col))
        seen.add(name)


def _deep(tree, depth: int = 100):
    """The first token of the first part of a parse tree nested more than ``depth`` levels deep
    (a chain ``1 + 1 + ...`` is as deep as it is long), found without recursion; None if none is."""
    stack = [(tree, 0)]
    while stack:
        node, d = stack.pop()
        if d > depth:
            return node.getSymbol() if hasattr(node, "getSymbol") else node.start
        stack.extend((child, d + 1) for child in getattr(node, "children", None) or ())
    return None


def _listener(file: str):
    """pymoca's AST listener, checking what its grammar leaves out: the name after ``end`` must
    be the class's own (``model M ... end M;``)."""
    from pymoca import parser as mp

    class Listener(mp.ASTListener):
        def exitClass_spec_comp(self, ctx) -> None:
            _same_end(ctx, file)
            super().exitClass_spec_comp(ctx)

        def exitClass_spec_extends(self, ctx) -> None:
            _same_end(ctx, file)
            super().exitClass_spec_extends(ctx)

    return Listener()


def _same_end(ctx, file: str) -> None:
    first, last = ctx.IDENT(0), ctx.IDENT(1)
    if first is not None and last is not None and first.getText() != last.getText():
        tok = last.getSymbol()
        raise InputError(f"syntax error: class {first.getText()!r} ends with 'end {last.getText()};'",
                         SourcePos(file=file, line=tok.line, col=tok.column + 1))


def parse_text(text: str, file: str, budget: int | None = None) -> ParsedFile:
    """Parse one Modelica source text; classes keyed by their full name (``within`` applied)."""
    import antlr4
    from pymoca import ast as mast
    from pymoca import parser as mp
    from pymoca.generated.ModelicaLexer import ModelicaLexer
    from pymoca.generated.ModelicaParser import ModelicaParser

    if len(text.encode("utf-8")) > MAX_SOURCE_BYTES:
        raise InputError(f"Modelica source larger than {MAX_SOURCE_BYTES} bytes", SourcePos(file=file, line=1, col=1))
    text = text.removeprefix("\ufeff")  # a byte order mark (MLS 13.4: UTF-8, the mark allowed)
    tokens = scan(text, file, budget)
    lexer = ModelicaLexer(antlr4.InputStream(text))
    parser = ModelicaParser(antlr4.CommonTokenStream(lexer))
    errors = mp.ModelicaParserErrorListener()
    for recognizer in (lexer, parser):
        recognizer.removeErrorListeners()
        recognizer.addErrorListener(errors)
    tree = None
    try:
        tree = parser.stored_definition()
        extra = parser.getCurrentToken()
        if extra.type != antlr4.Token.EOF:
            raise InputError(f"syntax error: {extra.text!r} where a class definition should begin",
                             SourcePos(file=file, line=extra.line, col=extra.column + 1))
        listener = _listener(file)
        antlr4.ParseTreeWalker().walk(listener, tree)
        root = mp.file_to_tree(listener.file_node)
    except mp.ModelicaSyntaxError as err:
        line, col = err.lineno or 1, max(err.offset or 1, 1)
        msg = err.msg if len(err.msg) <= 200 else err.msg[:200] + "..."  # ANTLR quotes what it cannot read
        msg = "".join(c if c.isprintable() else ascii(c)[1:-1] for c in msg)  # a NUL or control byte, say
        raise InputError(f"syntax error: {msg}", SourcePos(file=file, line=line, col=col)) from None
    except RecursionError:  # in the parser (at its token) or in the walk of the tree (at its deepest part)
        at = _deep(tree) if tree is not None else None
        at = at if at is not None else parser.getCurrentToken()
        raise InputError("Modelica source nested too deeply (expressions, classes or modifiers)",
                         SourcePos(file=file, line=at.line, col=at.column + 1)) from None
    positions: dict[int, tuple[int, int]] = {}
    conditional = set()  # pymoca's AST drops a declaration's condition: it is recorded here
    for ctx, node in listener.ast.items():
        if isinstance(node, (mast.Node, mast.Symbol)) and getattr(ctx, "start", None) is not None:
            positions.setdefault(id(node), (ctx.start.line, ctx.start.column + 1))
        if isinstance(ctx, ModelicaParser.Component_declarationContext) and ctx.condition_attribute() is not None:
            conditional.add(id(node))
    for node in listener.ast.values():
        if isinstance(node, mast.ClassModification):
            _modified_once(node, positions, file)
    named = {id(node): _named_arguments(ctx, listener.ast) for ctx, node in listener.ast.items()
             if isinstance(ctx, ModelicaParser.Primary_functionContext)}
    builtin = {"Real", "Integer", "Boolean", "String", "StateSelect", "Clock"}
    classes: dict[str, object] = {}
    for name, cls in root.classes.items():
        if name not in builtin:
            classes[name] = cls
            _walk_classes(name, cls, classes)
    return ParsedFile(file, classes, positions, frozenset(conditional), keep=listener, text=text,
                      named={k: v for k, v in named.items() if v}, tokens=tokens)


def _read(path: Path, budget: int) -> str:
    """The text of one source file of at most ``budget`` bytes (what :data:`MAX_SOURCE_BYTES`
    leaves after the files of the package read already)."""
    from sra_aug.errors import read_text_bounded

    try:
        size = path.stat().st_size
    except OSError as err:
        raise os_input_error(err, path, "read") from None
    if size > budget:
        raise InputError(f"Modelica source of more than {MAX_SOURCE_BYTES} bytes ({size} bytes here)", file_pos(path))
    return read_text_bounded(path, budget, "Modelica source")


def source_files(path: str | Path) -> list[Path]:
    """The files of a model: one ``.mo`` file, or every ``.mo`` of a package folder (sub-folders
    with a ``package.mo`` of their own); a file or folder linked from outside the folder is refused."""
    path = Path(path)
    if not path.is_dir():
        return [path]
    if not (path / "package.mo").is_file():
        raise InputError("a Modelica package folder needs a package.mo", file_pos(path))
    top = path.resolve()
    files = []
    for root, dirs, names in os.walk(path):
        dirs[:] = sorted(d for d in dirs if (Path(root) / d / "package.mo").is_file())
        # package.mo first: it declares the package (its imports) that the other files are `within`
        for f in [Path(root) / n for n in sorted(names, key=lambda n: (n != "package.mo", n)) if n.endswith(".mo")]:
            if not f.resolve().is_relative_to(top):
                raise InputError(f"unsupported: {f.name} links to a file outside the package folder {path}",
                                 file_pos(f))
            files.append(f)
        if len(files) > MAX_FILES:
            raise InputError(f"more than {MAX_FILES} Modelica files in the package folder", file_pos(path))
    return files


def parse_path(path: str | Path) -> list[ParsedFile]:
    """Parse a ``.mo`` file or a package folder (package.mo and the files beside it); the size
    and token limits hold for all its files together."""
    out, size, tokens = [], 0, 0
    for f in source_files(path):
        text = _read(f, MAX_SOURCE_BYTES - size)
        size += len(text.encode("utf-8"))
        out.append(parse_text(text, str(f), MAX_TOKENS - tokens))
        tokens += out[-1].tokens
        if Path(path).is_dir():
            _in_its_package(out[-1], f, Path(path))
    return out


def _in_its_package(pf: ParsedFile, f: Path, folder: Path) -> None:
    """MLS 13.4: a file of a package folder holds classes of the package of its folder (its
    ``within`` names that package): ``P/Sub/M.mo`` is ``within P.Sub;``."""
    parts = [folder.name, *f.parent.relative_to(folder).parts]
    package = ".".join(parts[:-1] if f.name == "package.mo" else parts)  # the top package.mo: no within
    # the packages the ``within`` names (P, P.Sub) and the classes inside the file's package
    stray = next((n for n in pf.classes if not (package + ".").startswith(n + ".") and not n.startswith(package + ".")),
                 None)
    if package and stray is not None:
        raise InputError(f"{f.name} in the folder of package {package} declares class {stray} (a file there "
                         f"begins with: within {package};)", file_pos(f))
