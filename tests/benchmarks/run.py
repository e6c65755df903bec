"""Run the benchmarks: `python tests/benchmarks/run.py [NAME…] [--json PATH]` prints a table of figures.

Each `bench_*.py` beside this file holds Benchmark objects (see harness.py) and imports the harness as
`from harness import benchmark`: Python puts this script's folder first on the path. NAME selects
benchmarks whose name contains it. Not part of the default test run.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
from pathlib import Path
from types import ModuleType

HERE = Path(__file__).resolve().parent


def _load(path: Path) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"benchmarks_{path.stem}", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def main(argv: list[str] | None = None) -> int:
    import harness

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="run only benchmarks whose name contains one of these")
    parser.add_argument("--json", type=Path, help="also write {name: {value, unit, target}} to this file")
    args = parser.parse_args(argv)

    found = []
    for path in sorted(HERE.glob("bench_*.py")):
        module = _load(path)
        found += [v for v in vars(module).values() if type(v).__name__ == "Benchmark"]
    chosen = [b for b in found if not args.names or any(n in b.name for n in args.names)]
    if not chosen:
        print("no benchmark matches", file=sys.stderr)
        return 2

    results: dict[str, dict[str, object]] = {}
    rows = []
    for bench in chosen:
        print(f"running {bench.name} …", file=sys.stderr, flush=True)
        value = float(bench.measure())
        ok = harness.meets(value, bench.target)
        results[bench.name] = {"value": value, "unit": bench.unit, "target": bench.target}
        verdict = {True: "ok", False: "MISSED", None: ""}[ok]
        rows.append((bench.name, f"{value:.4g}", bench.unit, bench.target, verdict))

    header = ("name", "value", "unit", "target", "")
    widths = [max(len(str(r[i])) for r in [header, *rows]) for i in range(len(header))]
    for row in [header, *rows]:
        print("  ".join(str(c).ljust(w) for c, w in zip(row, widths, strict=True)).rstrip())
    if args.json:
        args.json.write_text(json.dumps(results, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
