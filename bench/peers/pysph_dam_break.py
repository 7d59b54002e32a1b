"""PySPH's dam_break_2d example, with its --dx option made to work (PySPH 1.0b1).

In 1.0b1 the example builds its particles and its scheme from the module-level h and m, which
are computed once for dx = 0.03, so `--dx 0.01` gives particles of the wrong mass and smoothing
length. This wrapper resets them from --dx (and --hdx) before the application is set up.
`--threads N` (ours, removed before PySPH sees the arguments) runs with OpenMP on N threads
(N = 1: PySPH's serial code, its default). Everything else is passed to the example.

Run with /usr/bin/python3 (Debian's python3-pysph). Prints PySPH's own "Run took: X secs", then
"bench: N particles, S steps" (read by bench/benchlib.py).
"""

import os
import sys


def take_option(argv, name, default):
    """Removes `name VALUE` from argv and returns VALUE (or default)."""
    if name in argv:
        k = argv.index(name)
        value = argv[k + 1]
        del argv[k:k + 2]
        return value
    return default


def option_value(argv, name, default):
    """Returns the value of `name VALUE` in argv without removing it."""
    if name in argv:
        return argv[argv.index(name) + 1]
    return default


def main():
    argv = sys.argv[1:]
    threads = int(take_option(argv, "--threads", "1"))
    if threads > 1:
        os.environ["OMP_NUM_THREADS"] = str(threads)
    from compyle.config import get_config

    get_config().use_openmp = threads > 1

    from pysph.examples import dam_break_2d as db

    dx = float(option_value(argv, "--dx", db.dx))
    hdx = float(option_value(argv, "--hdx", db.hdx))
    db.dx = dx
    db.h = hdx * dx
    db.m = dx ** 2 * db.ro
    sys.argv = [sys.argv[0]] + argv
    app = db.DamBreak2D()
    app.run()
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    print("bench: %d particles, %d steps" % (n, app.solver.count))


if __name__ == "__main__":
    main()
