"""How long, and how much memory, reading a hostile state file takes before it is refused.

Usage::

    nice -n 5 python benchmarks/bench_hostile_inputs.py
    python benchmarks/bench_hostile_inputs.py --code /path/to/other/checkout --tag before

The files are the fuzz suite's hostile corpus (``tests/fuzz/missions.py``: alias bombs,
recursive aliases, 100000-deep nesting, binary and UTF-16 text, ...) plus a legitimate file
heavy in aliases and a large real state (paper U75G25) for scale. Each file is read with
``coroute.io.read_state`` in a fresh process: the best of three wall times, the peak of
``tracemalloc`` in a fourth read, and the growth of the process's peak resident memory
(``resource``); a read still going after ``--timeout`` seconds is stopped and recorded so.
``--code`` runs the same files against another checkout's ``coroute`` (a before/after: the
child imports nothing but ``coroute.io``).

Results: ``benchmarks/results/hostile_inputs[_TAG].csv`` and ``.md``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, SUITES, machine_tag, write_atomic, write_csv  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results"
CORPUS = ROOT / "tests" / "fuzz"
FIELDS = ("case", "bytes", "outcome", "best_s", "tracemalloc_peak_mib", "rss_growth_mib", "message", "code",
          "machine")
LARGE = SUITES / "U75G25" / "U75G25-0000.yaml"


def corpus() -> dict[str, bytes]:
    sys.path.insert(0, str(CORPUS))
    from missions import HOSTILE_FILES, MANY_ALIASES

    files = {name: content if isinstance(content, bytes) else content.encode("utf-8", "surrogatepass")
             for name, content in HOSTILE_FILES.items()}
    files["50000 aliases (legitimate)"] = MANY_ALIASES.encode()
    files["paper U75G25 state (legitimate)"] = LARGE.read_bytes()
    return files


def read_one(path: Path) -> dict:
    """In the child: time and memory of reading one file (imports only ``coroute.io``, old or new)."""
    from coroute.io import MissionFileError, read_state

    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    times, outcome, message = [], "read", ""
    for _ in range(3):
        start = time.perf_counter()
        try:
            read_state(path)
        except MissionFileError as exc:
            outcome, message = "refused", str(exc).replace(str(path), "FILE")
        except Exception as exc:  # what older code raised: recorded, it is the point of a comparison
            outcome, message = "traceback", f"{type(exc).__name__}: {exc}".splitlines()[0]
        times.append(time.perf_counter() - start)
    rss_after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    tracemalloc.start()
    try:
        read_state(path)
    except Exception:
        pass
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return {"bytes": path.stat().st_size, "outcome": outcome, "best_s": min(times),
            "tracemalloc_peak_mib": peak / 2**20, "rss_growth_mib": (rss_after - rss_before) / 1024,
            "message": message[:160]}


def measure(name: str, path: Path, code: Path | None, timeout: float) -> dict:
    env = dict(os.environ)
    if code is not None:
        env["PYTHONPATH"] = str(code) + os.pathsep + env.get("PYTHONPATH", "")
    start = time.perf_counter()
    try:
        proc = subprocess.run([sys.executable, __file__, "--one", str(path)], capture_output=True, text=True,
                              timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return {"case": name, "outcome": f"did not finish in {timeout:g} s", "best_s": time.perf_counter() - start}
    lines = [line for line in proc.stdout.splitlines() if line.startswith("{")]
    if not lines:
        last = (proc.stderr.strip().splitlines() or [f"exit {proc.returncode}"])[-1]
        return {"case": name, "outcome": "crashed", "message": last[:160]}
    return {"case": name, **json.loads(lines[-1])}


def _num(row: dict, key: str, scale: float = 1.0, spec: str = ".2f") -> str:
    return "-" if row.get(key) in (None, "") else format(float(row[key]) * scale, spec)


def markdown(rows: list[dict], title: str) -> str:
    lines = [f"# Reading hostile state files{title}", "",
             "Made by `benchmarks/bench_hostile_inputs.py`: `coroute.io.read_state` in a fresh process per file; "
             "best of three reads, `tracemalloc` peak of a fourth, growth of the peak resident memory.", "",
             "| file | bytes | outcome | best (ms) | tracemalloc peak (MiB) | RSS growth (MiB) | message |",
             "|---|---:|---|---:|---:|---:|---|"]
    for r in rows:
        message = str(r.get("message", "")).replace("|", "\\|")
        lines.append(f"| {r['case']} | {r.get('bytes', '-')} | {r['outcome']} | {_num(r, 'best_s', 1000, '.1f')} | "
                     f"{_num(r, 'tracemalloc_peak_mib')} | {_num(r, 'rss_growth_mib', spec='.1f')} | {message} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--code", type=Path, help="read with the coroute of this checkout instead")
    parser.add_argument("--tag", default="", help="suffix of the result files (e.g. before)")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds before a read is stopped")
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--one", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.one:
        print(json.dumps(read_one(Path(args.one))))
        return 0
    from coroute.bench.run import code_version

    code = str(args.code) if args.code else code_version()
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for k, (name, data) in enumerate(corpus().items()):
            path = Path(folder) / f"case-{k}.yaml"
            path.write_bytes(data)
            row = {**measure(name, path, args.code, args.timeout), "code": code, "machine": machine_tag()}
            rows.append(row)
            print(f"{name:34s} {row['outcome']:10s} {float(row.get('best_s') or 0) * 1000:9.1f} ms  "
                  f"{row.get('message', '')[:70]}", flush=True)
    stem = "hostile_inputs" + (f"_{args.tag}" if args.tag else "")
    write_csv(args.out / f"{stem}.csv", rows, FIELDS)
    write_atomic(args.out / f"{stem}.md", markdown(rows, f" ({args.tag})" if args.tag else ""))
    print(f"wrote {args.out / stem}.csv and .md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
