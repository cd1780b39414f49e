"""Not a test (pytest collects test_*.py only): PYTHONPATH=build/python python3 tests/python/bench_threads.py .
"""
# Two 10 cm³ phantom runs, one after the other and then in two threads at once: with the GIL
# released during the solve the threaded pair takes about as long as one run on an idle 2-core box.
import time, threading, os, sys
import surgery_planner as sp
src = sys.argv[1]
V, F = sp.load_model(f"{src}/resources/models/phantom-head.ply", units="mm")
M = sp.load_markers(f"{src}/resources/models/phantom-left-cheek.mrk.json")
sp.fat_grafting(V, F, M, 10)  # warm
for rep in range(3):
    t = time.perf_counter(); sp.fat_grafting(V, F, M, 10); sp.fat_grafting(V, F, M, 10); seq = time.perf_counter() - t
    t = time.perf_counter()
    ts = [threading.Thread(target=sp.fat_grafting, args=(V, F, M, 10)) for _ in range(2)]
    [x.start() for x in ts]; [x.join() for x in ts]
    par = time.perf_counter() - t
    # a Python loop beside one run: how much it got done
    n = 0; th = threading.Thread(target=sp.fat_grafting, args=(V, F, M, 10)); t = time.perf_counter(); th.start()
    while th.is_alive(): n += 1
    one = time.perf_counter() - t
    print(f"sequential 2 runs {seq:.2f} s, threaded 2 runs {par:.2f} s; beside one run ({one:.2f} s) a Python loop ran {n} iterations")
