#!/usr/bin/env python3
"""The triaxial series in one command: writes the decks, prepares the
specimen, runs the three cell pressures, builds each triaxial.csv, plots
and renders.

  python3 run_series.py                 the full specimen (9000 spheres), 50/100/200 kPa, to 20 %
  python3 run_series.py --small         the small one (900 spheres), to 10 %
  options: --jobs N (tests at once; default 1, one core each), --demfem PATH,
           --no-render (skip the ParaView picture)

Writes beside this script: prep_NAME.out/ (specimen.k), tri_NAME_P.out/
(the engine's outputs and triaxial.csv), triaxial_NAME.png, mohr_NAME.png,
series_NAME.csv, and specimen_NAME.png (pvbatch, under xvfb-run when there
is no display) of the 100 kPa test's last state.
"""
import argparse
import concurrent.futures
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
try:
    import matplotlib  # noqa: F401  (plots.py draws with it)
except ImportError:
    # A pyenv or venv python3 first on PATH often lacks it; Debian's has it
    # (python3-matplotlib, scripts/install-deps.sh).
    if os.path.exists("/usr/bin/python3") and os.path.realpath(sys.executable) != "/usr/bin/python3":
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    raise SystemExit("run_series.py: this python3 has no matplotlib (install python3-matplotlib)")
import make_decks  # noqa: E402
import plots  # noqa: E402


def run(demfem, deck, log_path):
    """One engine run in this folder, its progress to `log_path`; returns
    (deck, seconds, the engine's last line)."""
    t0 = time.time()
    with open(log_path, "w") as log:
        rc = subprocess.call([demfem, "run", deck], cwd=HERE, stdout=log, stderr=subprocess.STDOUT)
    with open(log_path) as log:
        lines = [l.rstrip() for l in log if l.strip()]
    if rc != 0:
        raise SystemExit(f"{deck} failed (exit {rc}); the end of {log_path}:\n" + "\n".join(lines[-5:]))
    return deck, time.time() - t0, lines


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--small", action="store_true")
    a.add_argument("--jobs", type=int, default=1)
    a.add_argument("--demfem", default=os.path.join(HERE, "..", "..", "build", "apps", "demfem"))
    a.add_argument("--no-render", action="store_true")
    args = a.parse_args()
    c = make_decks.SMALL if args.small else make_decks.FULL
    demfem = os.path.abspath(args.demfem)
    if not os.access(demfem, os.X_OK):
        raise SystemExit(f"{demfem}: no demfem program there (build it first, or give --demfem)")

    make_decks.write_case(c)
    t_start = time.time()
    print(f"preparing the {c.name} specimen ({c.n} spheres) ...", flush=True)
    _, secs, _ = run(demfem, f"prep_{c.name}.k", os.path.join(HERE, f"prep_{c.name}.log"))
    print(f"  prep_{c.name}.out/specimen.k in {secs:.0f} s", flush=True)

    decks = [f"tri_{c.name}_{kpa}.k" for kpa in c.pressures]
    print(f"running {', '.join(decks)} ({args.jobs} at a time; logs tri_{c.name}_P.log) ...", flush=True)
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run, demfem, d, os.path.join(HERE, d[:-2] + ".log")) for d in decks]
        for f in concurrent.futures.as_completed(futures):
            deck, secs, _ = f.result()
            print(f"  {deck} in {secs:.0f} s", flush=True)

    summaries, phi, coh = plots.build_and_plot(c)
    plots.report(summaries, phi, coh)
    print(f"  (triaxial_{c.name}.png, mohr_{c.name}.png, series_{c.name}.csv)")

    if not args.no_render:
        pvbatch = shutil.which("pvbatch")
        if pvbatch is None:
            print("  no pvbatch (Debian's paraview): the render is skipped; open "
                  f"tri_{c.name}_100.out/states.xdmf in ParaView")
        else:
            cmd = [pvbatch, os.path.join(HERE, "render.py"), f"tri_{c.name}_100.out/states.xdmf",
                   f"specimen_{c.name}.png"]
            if not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
                cmd = ["xvfb-run", "-a"] + cmd
            subprocess.call(cmd, cwd=HERE, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            print(f"  specimen_{c.name}.png" if os.path.exists(os.path.join(HERE, f"specimen_{c.name}.png"))
                  else "  the render failed (run render.py by hand to see why)")
    print(f"done in {(time.time() - t_start) / 60:.1f} minutes")


if __name__ == "__main__":
    main()
