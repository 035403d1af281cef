"""Prove that a change preserves behaviour: every example's outputs byte-identical to a baseline's.

For each ``examples/models/*.yaml`` the same command sequence runs once with this working tree's
code and once with the code of a baseline git revision (checked out into a temporary worktree):

1. ``sra simulate MODEL -o sim.csv`` (the simulate CSV);
2. ``sra augment MODEL [--select examples/selections/NAME.yaml] -o aug.yaml`` (the augment YAML);
3. ``sra sweep aug.yaml --fault ...`` over the first faults of the augmented model, each at
   intensity 0, 0.5 and 1 (or both states of a discrete fault), written as ``sweep.csv``, once
   scenario by scenario and once ``--batch``ed (the sweep tables; the manifest holds timings and
   is left out);
4. ``sra scale aug.yaml --json -o scaled.yaml`` (the scale table on stdout, the scaled model);
5. ``sra report sweep.csv --nominal MODEL -o report.html`` (the report).

Both runs see the same relative file names in fresh folders, with the same inputs (this tree's
examples) and a compile cache of their own (``SRA_CACHE_DIR``), so a digest can only differ when
the code's output does. An output that differs is made once more by the baseline: where the
baseline does not reproduce it either (a noise fault without a seed), it is reported as random,
not as a difference. The script prints one line per output and exits 1 when any differs.

    python benchmarks/outputs_identical.py --baseline b1617af --keep /tmp/ident
    python benchmarks/outputs_identical.py --baseline b1617af --reference /tmp/ident/baseline/digests.json
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: faults swept per example (the first ones of the augmented model): bounds the cost per example
SWEPT_FAULTS = 4


def _sra(tree: Path, cwd: Path, cache: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(tree), "SRA_CACHE_DIR": str(cache), "OPENBLAS_NUM_THREADS": "1"}
    return subprocess.run([sys.executable, "-c", "from sra_aug.cli import main; main()", *args],
                          cwd=cwd, env=env, capture_output=True, text=True, timeout=1800)


def _sweep_options(aug: Path) -> list[str]:
    """``--fault`` options for the first faults of an augmented model (read as plain YAML, so
    that the choice does not depend on either tree's code)."""
    import yaml

    faults = (yaml.safe_load(aug.read_text()) or {}).get("faults") or []
    options = []
    for fault in faults[:SWEPT_FAULTS]:
        discrete = fault.get("active") is not None and fault.get("intensity") is None
        options += ["--fault", f"{fault['name']}.active" if discrete else f"{fault['name']}=0,0.5,1"]
    return options


def run_examples(tree: Path, out: Path, models: list[Path]) -> dict[str, str]:
    """Run the command sequence with the code of ``tree``; {output: sha256 or 'exit N: ...'},
    also written to ``out/digests.json``."""
    digests: dict[str, str] = {}
    cache = out / ".cache"
    for model in models:
        name = model.stem
        work = out / name
        work.mkdir(parents=True)
        shutil.copy(model, work / "model.yaml")
        selection = ROOT / "examples" / "selections" / f"{name}.yaml"
        select = []
        if selection.exists():
            shutil.copy(selection, work / "selection.yaml")
            select = ["--select", "selection.yaml"]

        def step(label: str, *args: str, files: tuple[str, ...] = (), stdout: bool = False) -> bool:
            done = _sra(tree, work, cache, *args)
            key = f"{name}: {label}"
            if done.returncode not in (0, 3):  # 3: some scenarios or runs failed, still an output
                digests[key] = f"exit {done.returncode}: {done.stderr.strip().splitlines()[-1:]}"
                return False
            parts = [f"exit {done.returncode}"]
            parts += [hashlib.sha256((work / f).read_bytes()).hexdigest() if (work / f).exists() else f"{f} missing"
                      for f in files]
            if stdout:
                parts.append(hashlib.sha256(done.stdout.encode()).hexdigest())
            digests[key] = " ".join(parts)
            return True

        step("simulate CSV", "simulate", "model.yaml", "-o", "sim.csv", files=("sim.csv",))
        if not step("augment YAML", "augment", "model.yaml", *select, "-o", "aug.yaml", files=("aug.yaml",)):
            continue
        faults = _sweep_options(work / "aug.yaml")
        step("sweep table", "sweep", "aug.yaml", *faults, "-j", "1", "-q", "-o", "sweep.csv", files=("sweep.csv",))
        step("sweep table (batched)", "sweep", "aug.yaml", *faults, "--batch", "16", "-q", "-o", "batch.csv",
             files=("batch.csv",))
        step("scale table", "scale", "aug.yaml", "--json", "-o", "scaled.yaml", files=("scaled.yaml",), stdout=True)
        step("report", "report", "sweep.csv", "--nominal", "model.yaml", "-o", "report.html", files=("report.html",))
    (out / "digests.json").write_text(json.dumps(digests, indent=1, sort_keys=True))
    return digests


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", required=True, help="git revision whose outputs are the reference")
    ap.add_argument("--models", nargs="*", type=Path, default=sorted((ROOT / "examples" / "models").glob("*.yaml")))
    ap.add_argument("--keep", type=Path, help="keep both runs' outputs in this folder")
    ap.add_argument("--reference", type=Path,
                    help="the digests.json of an earlier run of the baseline (kept with --keep): not run again")
    args = ap.parse_args(argv)
    base = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="sra-identical-"))
    tree = base / "baseline-tree"
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(tree), args.baseline], check=True)
    try:
        reference = (json.loads(args.reference.read_text()) if args.reference
                     else run_examples(tree, base / "baseline", args.models))
        current = run_examples(ROOT, base / "current", args.models)
        # an output that differs is checked against a second baseline run: one the baseline does
        # not reproduce itself (a noise fault without a seed draws anew each run) proves nothing
        suspects = [m for m in args.models if any(k.startswith(f"{m.stem}: ") and reference.get(k) != current.get(k)
                                                   for k in set(reference) | set(current))]
        again = run_examples(tree, base / "baseline-again", suspects) if suspects else {}
    finally:
        subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], check=False)
        if not args.keep:
            shutil.rmtree(base, ignore_errors=True)
    differ = unreproducible = 0
    for key in sorted(set(reference) | set(current)):
        same = reference.get(key) == current.get(key)
        if same:
            print(f"same   {key}: {current.get(key)}")
        elif key in again and again[key] != reference.get(key):
            unreproducible += 1
            print(f"random {key}: the baseline gives another output each run ({reference.get(key)}; {again[key]})")
        else:
            differ += 1
            print(f"DIFFER {key}: {current.get(key)} (baseline: {reference.get(key)})")
    print(json.dumps({"baseline": args.baseline, "outputs": len(current), "differ": differ,
                      "unreproducible": unreproducible}))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
