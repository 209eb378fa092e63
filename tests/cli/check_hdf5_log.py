#!/usr/bin/python3
"""A run's log.h5 against its log.csv and log_columns.json, read with h5py
(an independent HDF5 reader): the same columns in the same order, every
value within the CSV's resolution (1e-6: both keep six decimals), each dataset's unit
the sidecar's. Usage: check_hdf5_log.py RUN_FOLDER"""
import csv
import json
import os
import sys

import h5py
import numpy as np

run = sys.argv[1]
with open(os.path.join(run, "log.csv"), newline="") as f:
    reader = csv.reader(f)
    header = next(reader)
    table = np.array([[float(x) for x in row] for row in reader])
sidecar = json.load(open(os.path.join(run, "log_columns.json")))
units = {c["name"]: c["unit"] for c in sidecar["columns"]}
problems = []
with h5py.File(os.path.join(run, "log.h5"), "r") as h5:
    names = [n.decode() if isinstance(n, bytes) else n for n in h5.attrs["columns"]]
    if names != header:
        problems.append(f"columns differ from log.csv's header: {len(names)} vs {len(header)}")
    for k, name in enumerate(header):
        if name not in h5:
            problems.append(f"no dataset {name}")
            continue
        d = h5[name]
        if d.shape != (table.shape[0],):
            problems.append(f"{name}: {d.shape[0]} rows, log.csv has {table.shape[0]}")
            continue
        worst = float(np.max(np.abs(d[:] - table[:, k]))) if table.shape[0] else 0.0
        # Both hold six decimals: the CSV rounds, HDF5's scale-offset filter may
        # land on the neighbouring micro-unit.
        if worst > 1e-6 + 1e-12 * float(np.max(np.abs(table[:, k]), initial=0.0)):
            problems.append(f"{name}: differs from log.csv by up to {worst:g}")
        unit = d.attrs["unit"]
        unit = unit.decode() if isinstance(unit, bytes) else unit
        if unit != units.get(name):
            problems.append(f"{name}: unit '{unit}', log_columns.json says '{units.get(name)}'")
if "log.h5" not in sidecar.get("files", []):
    problems.append("log_columns.json does not list log.h5")
if problems:
    sys.exit("log.h5: " + "; ".join(problems[:10]))
csv_size = os.path.getsize(os.path.join(run, "log.csv"))
h5_size = os.path.getsize(os.path.join(run, "log.h5"))
print(f"ok: log.h5 holds {len(header)} columns x {table.shape[0]} rows as log.csv does; "
      f"{h5_size / 1e6:.2f} MB against {csv_size / 1e6:.2f} MB ({csv_size / h5_size:.1f}x smaller)")
