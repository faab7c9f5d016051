"""Run every benchmark part that is present and print one JSON line of figures last."""

from __future__ import annotations

import argparse
import importlib
import json
import sys
import time
import traceback

PARTS = (("engine", "bench_engine"), ("landing", "bench_landing"),
         ("controller", "bench_controller"), ("ros_stack", "bench_ros_stack"))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench", description=__doc__)
    ap.add_argument("--only", nargs="*", default=None,
                    help=f"parts to run (default all): {[p for p, _ in PARTS]}")
    args = ap.parse_args(argv)
    figures: dict[str, object] = {}
    failed = []
    for part, fn_name in PARTS:
        if args.only is not None and part not in args.only:
            continue
        try:
            mod = importlib.import_module(f"bench.{part}")
        except ModuleNotFoundError as exc:
            if exc.name == f"bench.{part}":
                print(f"[bench] {part}: not present, skipped")
                continue
            raise
        print(f"[bench] {part} ...", flush=True)
        t0 = time.perf_counter()
        try:
            figures.update(getattr(mod, fn_name)())
        except Exception:  # a failing part is reported, the others still run
            traceback.print_exc()
            failed.append(part)
        print(f"[bench] {part} took {time.perf_counter() - t0:.1f} s", flush=True)
    if failed:
        figures["failed_parts"] = failed
    print(json.dumps(figures, sort_keys=True))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
