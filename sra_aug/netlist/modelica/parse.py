"""Modelica source -> pymoca class trees with source positions, one file or a package folder.

pymoca's ANTLR grammar parses the text. Its AST keeps no positions, so the parse-tree walk is
run here with pymoca's own listener (the steps of ``pymoca.parser.parse``, without its on-disk
parse cache) and afterwards every AST node the listener built is mapped to the position of the
parse-tree context it came from. A syntax error is an InputError at its line and column.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from sra_aug.errors import InputError
from sra_aug.netlist.model import SourcePos

#: Larger sources are refused before parsing (the ANTLR parse tree costs about 1 kB a token).
MAX_SOURCE_BYTES = 2 * 1024 * 1024
#: A package folder holds at most this many files (and this much source in all).
MAX_FILES = 200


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


def parse_text(text: str, file: str) -> ParsedFile:
    """Parse one Modelica source text; classes keyed by their full name (``within`` applied)."""
    import antlr4
    from pymoca import ast as mast
    from pymoca import parser as mp
    from pymoca.generated.ModelicaLexer import ModelicaLexer
    from pymoca.generated.ModelicaParser import ModelicaParser

    if len(text.encode("utf-8")) > MAX_SOURCE_BYTES:
        raise InputError(f"Modelica source larger than {MAX_SOURCE_BYTES} bytes", SourcePos(file=file, line=1, col=1))
    lexer = ModelicaLexer(antlr4.InputStream(text))
    parser = ModelicaParser(antlr4.CommonTokenStream(lexer))
    errors = mp.ModelicaParserErrorListener()
    for recognizer in (lexer, parser):
        recognizer.removeErrorListeners()
        recognizer.addErrorListener(errors)
    try:
        tree = parser.stored_definition()
        listener = mp.ASTListener()
        antlr4.ParseTreeWalker().walk(listener, tree)
        root = mp.file_to_tree(listener.file_node)
    except mp.ModelicaSyntaxError as err:
        line, col = err.lineno or 1, max(err.offset or 1, 1)
        raise InputError(f"syntax error: {err.msg}", SourcePos(file=file, line=line, col=col)) from None
    except RecursionError:
        raise InputError("Modelica source nested too deeply", SourcePos(file=file, line=1, col=1)) from None
    positions: dict[int, tuple[int, int]] = {}
    conditional = set()  # pymoca's AST drops a declaration's condition: it is recorded here
    for ctx, node in listener.ast.items():
        if isinstance(node, (mast.Node, mast.Symbol)) and getattr(ctx, "start", None) is not None:
            positions.setdefault(id(node), (ctx.start.line, ctx.start.column + 1))
        if isinstance(ctx, ModelicaParser.Component_declarationContext) and ctx.condition_attribute() is not None:
            conditional.add(id(node))
    named = {id(node): _named_arguments(ctx, listener.ast) for ctx, node in listener.ast.items()
             if isinstance(ctx, ModelicaParser.Primary_functionContext)}
    builtin = {"Real", "Integer", "Boolean", "String", "StateSelect", "Clock"}
    classes: dict[str, object] = {}
    for name, cls in root.classes.items():
        if name not in builtin:
            classes[name] = cls
            _walk_classes(name, cls, classes)
    return ParsedFile(file, classes, positions, frozenset(conditional), keep=listener, text=text,
                      named={k: v for k, v in named.items() if v})


def _read(path: Path) -> str:
    try:
        size = path.stat().st_size
        if size > MAX_SOURCE_BYTES:
            raise InputError(f"Modelica source is {size} bytes, more than {MAX_SOURCE_BYTES}",
                             SourcePos(file=str(path), line=1, col=1))
        return path.read_bytes().decode("utf-8")
    except OSError as err:
        raise InputError(f"{path}: cannot read: {err.strerror}") from None
    except UnicodeDecodeError as err:
        raise InputError("file is not valid UTF-8", SourcePos(file=str(path), line=1, col=err.start + 1)) from None


def source_files(path: str | Path) -> list[Path]:
    """The files of a model: one ``.mo`` file, or every ``.mo`` of a package folder."""
    path = Path(path)
    if not path.is_dir():
        return [path]
    if not (path / "package.mo").is_file():
        raise InputError(f"{path}: a Modelica package folder needs a package.mo")
    files = []
    for root, dirs, names in os.walk(path):
        dirs[:] = sorted(d for d in dirs if (Path(root) / d / "package.mo").is_file())
        # package.mo first: it declares the package (its imports) that the other files are `within`
        files += [Path(root) / n for n in sorted(names, key=lambda n: (n != "package.mo", n)) if n.endswith(".mo")]
        if len(files) > MAX_FILES:
            raise InputError(f"{path}: more than {MAX_FILES} Modelica files")
    return files


def parse_path(path: str | Path) -> list[ParsedFile]:
    """Parse a ``.mo`` file or a package folder (package.mo and the files beside it)."""
    return [parse_text(_read(f), str(f)) for f in source_files(path)]
