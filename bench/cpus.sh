# Sourced by the bench scripts: usable_cpus prints the CPUs this process may run on, in order,
# on one line (the affinity mask, which taskset and containers can narrow).
usable_cpus() { /usr/bin/python3 -c 'import os; print(*sorted(os.sched_getaffinity(0)))'; }
