#!/usr/bin/python3
"""One process's wall clock, and nothing else's: runs COMMAND once and prints
the microseconds from just before it is started (subprocess, which starts it
by vfork and exec) until it has exited, on a line of its own, then the
command's stdout. A shell's `$(date +%s%N)` on each side of a command would
count a `date` process (and a fork of the shell) too: 5-15 ms on a shared
machine, more than a small resample's sampling.

    bench/process_wall.py COMMAND [ARGS...]
"""

import subprocess
import sys
import time

start = time.perf_counter()
done = subprocess.run(sys.argv[1:], stdout=subprocess.PIPE, check=True)
elapsed_us = round((time.perf_counter() - start) * 1e6)
sys.stdout.write(f"{elapsed_us}\n")
sys.stdout.buffer.write(done.stdout)
