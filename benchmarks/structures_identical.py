"""Prove that a compiler change is exact: every compiled structure byte-identical to a baseline's.

For each model (every example and its augmented form, every YAML and Modelica model under
tests/data that compiles, chains of 1 to 1,000 masses) the compiled structure is digested twice,
once with this working tree's code and once with the code of a baseline git revision (checked
out into a temporary worktree), both on the same input files: the generated source, the affine
layout, the names of states, parameters, outputs and relations, the counts of the stages and the
``--emit`` stage texts (which print the flattened equations, the alias table and the blocks).
Identical structures give identical outputs, so this is the quick check (about a minute) of a
change to the passes; ``outputs_identical.py`` runs the commands end to end. A model that fails
to compile is digested by its error. The script prints one line per model that differs and
exits 1 when any does.

    python benchmarks/structures_identical.py --baseline 17063cb
"""

from __future__ import annotations

import argparse
import glob
import hashlib
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: chain sizes digested besides the model files
CHAINS = (1, 2, 3, 7, 50, 300, 1000)


def model_files(aug_dir: Path) -> list[str]:
    """The model files, the augmented examples written into ``aug_dir`` by this tree's ``sra augment``."""
    files = []
    for pattern in ("examples/models/*.yaml", "tests/data/msl/*.yaml", "tests/data/msl/*/*.yaml",
                    "tests/data/msl/*/*.mo", "tests/data/sim/*.yaml", "tests/data/subsys/top.yaml"):
        files += sorted(glob.glob(str(ROOT / pattern)))
    for f in sorted(glob.glob(str(ROOT / "examples/models/*.yaml"))):
        sel = ROOT / "examples/selections" / Path(f).name
        out = aug_dir / ("aug_" + Path(f).name)
        cmd = [sys.executable, "-c", "from sra_aug.cli import main; main()", "augment", f, "-o", str(out)]
        cmd += ["--select", str(sel)] if sel.exists() else []
        if subprocess.run(cmd, capture_output=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}).returncode == 0:
            files.append(str(out))
    return files


def digest(structure) -> str:
    """A digest of everything compile-time about a structure that its outputs depend on."""
    st = structure
    h = hashlib.sha1(st.source.encode())
    for a in (st.affine_rows, st.affine_cols, st.rest_rows, st.jac_rows, st.jac_cols):
        h.update(repr([int(v) for v in a]).encode())
    h.update(repr((st.states, st.param_names, st.output_names, st.relations,
                   {k: text() for k, text in st.stages.items()},
                   {k: v for k, v in st.stats.items() if not k.startswith("t_")})).encode())
    return h.hexdigest()[:16]


def digest_all(files: list[str]) -> dict[str, str]:
    """Digests by model (run in a process whose sra_aug is the tree under test)."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from bench_chain import chain_model

    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim.compile import compile_model

    out = {}
    for f in files:
        try:
            out[f] = digest(compile_model(resolve(load(f))).structure)
        except Exception as err:  # noqa: BLE001 - a model that does not compile is digested by its error
            out[f] = f"error: {type(err).__name__}: {err}"
    for n in CHAINS:
        out[f"chain{n}"] = digest(compile_model(chain_model(n)).structure)
    return out


def _digests_of(tree: Path, files: list[str], out: Path) -> dict[str, str]:
    env = {**os.environ, "PYTHONPATH": str(tree), "SRA_CACHE": "off"}
    subprocess.run([sys.executable, str(Path(__file__).resolve()), "--digest", str(out), *files],
                   check=True, cwd=ROOT, env=env)
    return json.loads(out.read_text())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", help="git revision to compare with")
    ap.add_argument("--digest", help=argparse.SUPPRESS)  # internal: write this process's digests
    ap.add_argument("files", nargs="*", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.digest:
        Path(args.digest).write_text(json.dumps(digest_all(args.files), indent=1))
        return 0
    if not args.baseline:
        ap.error("--baseline REV is required")
    with tempfile.TemporaryDirectory() as tmp:
        tmp_path = Path(tmp)
        tree = tmp_path / "baseline"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(tree), args.baseline], check=True)
        try:
            files = model_files(tmp_path)
            base = _digests_of(tree, files, tmp_path / "base.json")
            ours = _digests_of(ROOT, files, tmp_path / "ours.json")
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], check=False)
        differ = [k for k in ours if ours[k] != base.get(k)]
        for k in differ:
            print(f"differs: {os.path.relpath(k, ROOT) if os.path.isabs(k) else k}")
        errors = sum(v.startswith("error") for v in ours.values())
        print(f"{len(ours)} structures ({errors} of them errors, digested by their message), {len(differ)} differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
