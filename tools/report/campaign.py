#!/usr/bin/python3
"""Summary of a leggo campaign folder (plan.json, runs/CELL/seedN/metrics.json).

Usage: campaign.py CAMPAIGN_FOLDER

Writes summary.json (per cell: runs planned and finished, successes, success
rate over the finished runs with its 95 % Wilson interval, medians of the
walking metrics; every failure with its reason and the command that re-runs
it alone), campaign.html, and figures: a heat map of success rate over the
first two numeric parameters (one per value of the others; cells with no
finished run grey), and box plots of the walked share of the command per
value of each parameter.

Only finished runs are scored (metrics.json with complete: true; a fall is a
finished run that failed). A run that was not started, was interrupted or
ended without a result is not a failure of the robot: the campaign is then
incomplete, the summary says how many of each, and the exit status is 5.
Exit 2 when the folder is not a planned campaign.
"""
import html
import json
import math
import os
import shlex
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

UNITS = {"speed": "m/s", "rock_height": "m", "payload": "kg", "step_frequency": "Hz"}
Z95 = 1.959963984540054  # two-sided 95 % normal quantile


EXIT_INCOMPLETE = 5  # leggo's exit status for a batch with runs that did not finish (exit_codes.hpp)

# What became of a planned run, besides finishing.
NOT_RUN, INTERRUPTED, NO_RESULT = "not run", "interrupted", "ended without a result"


class CampaignError(Exception):
    pass


def shown(name, value):
    """A parameter's value as shown: a file (scenario, plant) by its name alone."""
    return os.path.splitext(os.path.basename(value))[0] if name in ("scenario", "plant") else value


def wilson(successes, n):
    """95 % Wilson score interval of a binomial proportion (good at 0 and 1 and small n)."""
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    centre = (p + Z95 ** 2 / (2 * n)) / (1 + Z95 ** 2 / n)
    half = Z95 * math.sqrt(p * (1 - p) / n + Z95 ** 2 / (4 * n * n)) / (1 + Z95 ** 2 / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def unfinished(run):
    """Why a planned run has no finished result (NOT_RUN, INTERRUPTED,
    NO_RESULT), or None when it finished. Its output file (FOLDER.txt, written
    as it starts) tells a run never started from one that ended without a
    result (a full disk, a crash)."""
    folder = run["folder"]
    for where in (folder, folder + ".partial"):
        path = os.path.join(where, "metrics.json")
        if os.path.exists(path):
            try:
                with open(path) as f:
                    complete = json.load(f).get("complete") is True
            except (json.JSONDecodeError, AttributeError):
                return NO_RESULT
            if where == folder and complete:
                return None
            return INTERRUPTED
    return NO_RESULT if os.path.exists(folder + ".txt") else NOT_RUN


def outcome(run, success):
    """(success, reason, metrics) of one finished run; `success`: the plan's
    further conditions (0: none)."""
    with open(os.path.join(run["folder"], "metrics.json")) as f:
        m = json.load(f)
    with open(run["scenario"]) as f:
        target = (yaml.safe_load(f) or {}).get("distance") or 0.0
    if m["fell"]:
        return False, f"fell after {m['distance_m']:.1f} m", m
    if m.get("stalled"):
        return False, f"stalled: {m.get('progress_m', 0.0):.1f} m along the commanded path", m
    path = m.get("path_following")
    if path and not path["goal_reached"]:
        return False, f"goal not reached: {path['goal_error_m']:.2f} m from it at the end", m
    # Progress along the commanded path (runs before it was measured: the straight-line distance).
    if target and "target_reached" in m and not m["target_reached"]:
        return False, f"stopped short: {m['progress_m']:.1f} of {target:g} m along the commanded path in the time allowed", m
    if target and "target_reached" not in m and m["distance_m"] < 0.99 * target:
        return False, f"stopped short: {m['distance_m']:.1f} of {target:g} m in the time allowed", m
    share = walked_share(m)
    if success.get("min_walked_share") and share is not None and share < success["min_walked_share"]:
        return False, f"walked {share:.0%} of the commanded speed (at least {success['min_walked_share']:.0%} asked)", m
    if success.get("max_cross_track_m") and m.get("cross_track_max_m", 0.0) > success["max_cross_track_m"]:
        return False, (f"{m['cross_track_max_m']:.2f} m off the commanded path "
                       f"(at most {success['max_cross_track_m']:g} m asked)"), m
    return True, "", m


def walked_share(m):
    return m["mean_speed_mps"] / m["commanded_speed_mps"] if m and m["commanded_speed_mps"] > 0 else None


def fig_heatmaps(plan, cells, out):
    numeric = [i for i, p in enumerate(plan["parameters"]) if p["numeric"]]
    if len(numeric) < 2:
        return []
    xi, yi = numeric[0], numeric[1]
    params = plan["parameters"]
    others = [i for i in range(len(params)) if i not in (xi, yi)]
    groups = {}
    for cell in cells.values():
        key = tuple(cell["values"][i] for i in others)
        groups.setdefault(key, []).append(cell)
    xs, ys = params[xi]["values"], params[yi]["values"]
    n = len(groups)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n + 1.2, 3.8), constrained_layout=True, squeeze=False)
    order = lambda item: [params[i]["values"].index(v) for i, v in zip(others, item[0])]  # the file's order
    for axis, (key, group) in zip(axes[0], sorted(groups.items(), key=order)):
        grid = [[float("nan")] * len(xs) for _ in ys]
        label = [[""] * len(xs) for _ in ys]
        for cell in group:
            r, c = ys.index(cell["values"][yi]), xs.index(cell["values"][xi])
            if cell["success_rate"] is not None:
                grid[r][c] = cell["success_rate"]
            label[r][c] = f"{cell['successes']}/{cell['finished']}"
            if cell["finished"] < cell["runs"]:
                label[r][c] += f"\n({cell['runs'] - cell['finished']} not run)"
        cmap = plt.get_cmap("RdYlGn").copy()
        cmap.set_bad("lightgrey")  # a cell with no finished run: no rate to show
        image = axis.imshow(grid, origin="lower", cmap=cmap, vmin=0, vmax=1, aspect="auto")
        for r in range(len(ys)):
            for c in range(len(xs)):
                axis.text(c, r, label[r][c], ha="center", va="center", fontsize=8)
        axis.set_xticks(range(len(xs)), xs)
        axis.set_yticks(range(len(ys)), ys)
        axis.set_xlabel(f"{params[xi]['name']} [{UNITS.get(params[xi]['name'], '')}]")
        axis.set_ylabel(f"{params[yi]['name']} [{UNITS.get(params[yi]['name'], '')}]")
        axis.set_title(", ".join(f"{params[i]['name']} {shown(params[i]['name'], v)}" for i, v in zip(others, key))
                       or "all runs", fontsize=10)
    fig.colorbar(image, ax=axes[0].tolist(), label="success rate")
    fig.suptitle(f"Campaign {plan['name']}: share of runs that succeeded")
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"heatmap.{ext}"), dpi=110, bbox_inches="tight")
    plt.close(fig)
    return [("Success rate per cell", "heatmap.png")]


def fig_boxes(plan, runs, out):
    params = plan["parameters"]
    if not params:
        return []
    fig, axes = plt.subplots(1, len(params), figsize=(3.6 * len(params) + 0.8, 3.6), constrained_layout=True, squeeze=False)
    for i, (axis, p) in enumerate(zip(axes[0], params)):
        data = [[s for r in runs if r["values"][i] == v and (s := walked_share(r["metrics"])) is not None]
                for v in p["values"]]
        axis.boxplot([d if d else [float("nan")] for d in data])
        axis.set_xticks(range(1, len(p["values"]) + 1), [shown(p["name"], v) for v in p["values"]],
                        rotation=30 if len(p["values"]) > 4 else 0)
        axis.set_xlabel(f"{p['name']}" + (f" [{UNITS[p['name']]}]" if p["name"] in UNITS else ""))
        axis.set_ylabel("walked / commanded speed")
        axis.grid(True, alpha=0.3)
    fig.suptitle(f"Campaign {plan['name']}: walked share of the command, per parameter value (finished runs)")
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"boxes.{ext}"), dpi=110, bbox_inches="tight")
    plt.close(fig)
    return [("Walked share of the command per parameter value", "boxes.png")]


def median_of(ms, key):
    values = [m[key] for m in ms if m is not None and m.get(key) is not None]
    return statistics.median(values) if values else None


def summarise(folder):
    plan_path = os.path.join(folder, "plan.json")
    if not os.path.exists(plan_path):
        raise CampaignError(f"{folder} is not a campaign folder (no plan.json)")
    with open(plan_path) as f:
        plan = json.load(f)
    runs = []
    for run in plan["runs"]:
        why = unfinished(run)
        if why is None:
            ok, reason, m = outcome(run, plan.get("success", {}))
        else:
            ok, reason, m = False, why, None
        runs.append(dict(run, finished=why is None, success=ok, reason=reason, metrics=m))
    cells = {}
    for r in runs:
        c = cells.setdefault(r["cell"], {"cell": r["cell"], "values": r["values"], "members": []})
        c["members"].append(r)
    for c in cells.values():
        done = [r for r in c["members"] if r["finished"]]
        ms = [r["metrics"] for r in done]
        c["runs"] = len(c["members"])
        c["finished"] = len(done)
        c["successes"] = sum(1 for r in done if r["success"])
        c["success_rate"] = c["successes"] / c["finished"] if done else None
        c["ci95"] = list(wilson(c["successes"], c["finished"]))
        c["median"] = {k: median_of(ms, k) for k in ("mean_speed_mps", "distance_m", "cross_track_max_m",
                                                     "lateral_velocity_rms_mps", "body_height_p2p_m")}
        shares = [s for m in ms if (s := walked_share(m)) is not None]
        c["median"]["walked_share"] = statistics.median(shares) if shares else None
    failures = [{"cell": r["cell"], "seed": r["seed"], "reason": r["reason"],
                 "rerun": "leggo run " + shlex.quote(r["scenario"]) + " --out " +
                          shlex.quote(os.path.join(folder, "rerun", r["cell"] + f"_seed{r['seed']}"))}
                for r in runs if r["finished"] and not r["success"]]
    missing = {why: [{"cell": r["cell"], "seed": r["seed"]} for r in runs if r["reason"] == why and not r["finished"]]
               for why in (NOT_RUN, INTERRUPTED, NO_RESULT)}
    finished = sum(1 for r in runs if r["finished"])
    summary = {"name": plan["name"], "source": plan["source"], "seeds": plan["seeds"],
               "success": plan.get("success", {}),
               "parameters": plan["parameters"], "runs": len(runs), "finished": finished,
               "complete": finished == len(runs),
               "unfinished": {why: len(v) for why, v in missing.items()},
               "unfinished_runs": missing,
               "successes": sum(1 for r in runs if r["success"]),
               "cells": [{k: v for k, v in c.items() if k != "members"} for c in cells.values()],
               "failures": failures}
    figures = fig_heatmaps(plan, cells, folder) + fig_boxes(plan, runs, folder)
    write_atomically(os.path.join(folder, "summary.json"), json.dumps(summary, indent=2) + "\n")
    write_atomically(os.path.join(folder, "campaign.html"), page(summary, figures))
    print_table(summary)
    print(os.path.join(folder, "campaign.html"))
    return summary["complete"]


def write_atomically(path, text):
    partial = path + ".partial"
    with open(partial, "w") as f:
        f.write(text)
    os.replace(partial, path)


def fmt(x, digits=3):
    return "—" if x is None else f"{x:.{digits}f}"


def success_text(success):
    parts = []
    if success.get("min_walked_share"):
        parts.append(f"walked at least {success['min_walked_share']:.0%} of the commanded speed")
    if success.get("max_cross_track_m"):
        parts.append(f"stayed within {success['max_cross_track_m']:g} m of the commanded path")
    return "".join(", and " + p for p in parts)


def incomplete_text(summary):
    """"incomplete: 356 of 360 runs not finished (352 not run, 4 interrupted)", or ""."""
    if summary["complete"]:
        return ""
    counts = ", ".join(f"{n} {why}" for why, n in summary["unfinished"].items() if n)
    return (f"incomplete: {summary['runs'] - summary['finished']} of {summary['runs']} runs not finished "
            f"({counts}); only the {summary['finished']} finished runs are scored")


def rate(c):
    return "   —  " if c["success_rate"] is None else f"{c['success_rate']:6.1%}"


def print_table(summary):
    if not summary["complete"]:
        print(f"campaign {summary['name']}: {incomplete_text(summary)} (--resume runs the rest)")
    print(f"campaign {summary['name']}: {summary['successes']} of {summary['finished']} finished runs succeeded "
          f"(walked their distance without falling{success_text(summary['success'])})")
    for c in summary["cells"]:
        lo, hi = c["ci95"]
        print(f"  {c['cell']:50s} {c['successes']:3d}/{c['finished']:<3d} {rate(c)}  "
              f"[{lo:.2f}, {hi:.2f}]  walked {fmt(c['median']['walked_share'], 2)} of the command"
              + (f"  ({c['runs'] - c['finished']} of {c['runs']} not finished)" if c["finished"] < c["runs"] else ""))


def page(summary, figures):
    e = html.escape
    params = [p["name"] for p in summary["parameters"]]
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>leggo campaign</title>",
             "<style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}"
             "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
             "th{background:#eee}img{max-width:100%}code{font-size:85%}</style></head><body>",
             f"<h1>Campaign {e(summary['name'])}</h1>",
             (f"<p style='background:#fde2e2;padding:6px'><b>{e(incomplete_text(summary))}.</b> "
              "Grey cells have no finished run; <code>leggo campaign FILE --out FOLDER --resume</code> runs the "
              "rest.</p>" if not summary["complete"] else ""),
             f"<p>{e(summary['source'])}: {summary['runs']} runs planned ({summary['seeds']} seeds per cell), "
             f"{summary['finished']} finished, {summary['successes']} succeeded. Success: the run reached its "
             "scenario's distance within 1 % and did not fall" + success_text(summary["success"]) +
             "; the rate and its interval (the 95 % Wilson score interval) are over the cell's finished runs.</p>",
             "<h2>Cells</h2><table id='cells'><tr>" + "".join(f"<th>{e(p)}</th>" for p in params) +
             "<th>successes</th><th>success rate [95 % interval]</th><th>median walked share</th>"
             "<th>median speed [m/s]</th><th>median cross-track max [m]</th></tr>"]
    for c in summary["cells"]:
        lo, hi = c["ci95"]
        parts.append("<tr>" + "".join(f"<td>{e(shown(p, v))}</td>" for p, v in zip(params, c["values"])) +
                     f"<td>{c['successes']} of {c['finished']}" +
                     (f" ({c['runs'] - c['finished']} of {c['runs']} not finished)" if c["finished"] < c["runs"] else "") +
                     "</td><td>" + ("—" if c["success_rate"] is None else f"{c['success_rate']:.0%} [{lo:.2f}, {hi:.2f}]") +
                     "</td>"
                     f"<td>{fmt(c['median']['walked_share'], 2)}</td><td>{fmt(c['median']['mean_speed_mps'])}</td>"
                     f"<td>{fmt(c['median']['cross_track_max_m'])}</td></tr>")
    parts.append("</table>")
    for title, name in figures:
        parts.append(f"<h2>{e(title)}</h2><p><img src='{e(name)}' alt='{e(title)}'><br>"
                     f"<a href='{e(name.replace('.png', '.svg'))}'>SVG</a></p>")
    parts.append(f"<h2>Failures ({len(summary['failures'])})</h2>")
    if summary["failures"]:
        parts.append("<table><tr><th>cell</th><th>seed</th><th>what happened</th><th>re-run it alone</th></tr>")
        for f in summary["failures"]:
            parts.append(f"<tr><td>{e(f['cell'])}</td><td>{f['seed']}</td><td>{e(f['reason'])}</td>"
                         f"<td><code>{e(f['rerun'])}</code></td></tr>")
        parts.append("</table>")
    parts.append("</body></html>\n")
    return "".join(parts)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    try:
        if not summarise(sys.argv[1]):
            sys.exit(EXIT_INCOMPLETE)
    except CampaignError as e:
        print(f"campaign: {e}", file=sys.stderr)
        sys.exit(2)
    except (KeyError, json.JSONDecodeError) as e:
        print(f"campaign: {sys.argv[1]}/plan.json is not a campaign plan ({e})", file=sys.stderr)
        sys.exit(2)
    except OSError as e:  # a full disk, a folder that cannot be written: said, not a traceback
        print(f"campaign: {e.filename}: {e.strerror}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
