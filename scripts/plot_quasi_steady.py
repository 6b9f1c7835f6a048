#!/usr/bin/python3
"""Draw the quasi-steady analysis (paper Figures 17 and 18) and the surf-riding threshold
lines from broach's CSV files.

  plot_quasi_steady.py DIR                  DIR/quasi_steady.csv -> DIR/fig17_*.png, DIR/fig18_*.png
  plot_quasi_steady.py --thresholds CSV OUT_PREFIX [--simulated BOUNDARIES_CSV] [--title TEXT]
                                            threshold lines (broach surf-threshold --csv): one figure
                                            per plane of the CSV, OUT_PREFIX_lambda_at_H<value>.png (Fr
                                            against lambda/L at a fixed H/lambda) and
                                            OUT_PREFIX_H_at_lambda<value>.png; with --simulated, the
                                            capture boundaries of a `broach maps` boundaries.csv on the
                                            same planes (heading 0, into surf-riding), as intervals

Colours follow the paper: 20 deg blue, 40 deg green; other headings take the next colours.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {20.0: "tab:blue", 40.0: "tab:green"}
OTHERS = ["tab:red", "tab:purple", "tab:orange", "tab:brown"]


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def by_heading(rows):
    out = {}
    for r in rows:
        out.setdefault(float(r["heading_deg"]), []).append(r)
    for h in out:
        out[h].sort(key=lambda r: float(r["xi_over_lambda"]))
    return out


def colour(h, i):
    return COLOURS.get(round(h, 6), OTHERS[i % len(OTHERS)])


def closed(xs, ys):
    # The grid is periodic: repeat the first point at xi/lambda = 1.
    return xs + [xs[0] + 1.0], ys + [ys[0]]


def plot_quasi_steady(d):
    rows = read_rows(os.path.join(d, "quasi_steady.csv"))
    summary = {}
    sp = os.path.join(d, "summary.json")
    if os.path.exists(sp):
        with open(sp) as f:
            summary = json.load(f)
    heads = by_heading(rows)
    eq = {round(h["heading_deg"], 6): h for h in summary.get("headings", [])}
    title = ""
    if summary:
        title = "Fr %.2f, H/$\\lambda$ %.2f, $\\lambda$/L %.2f" % (
            summary["Fr"], summary["H_over_lambda"], summary["lambda_over_L"])
    # Figure 17: X_wave and -Delta X.
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for i, (h, rs) in enumerate(sorted(heads.items())):
        x = [float(r["xi_over_lambda"]) for r in rs]
        c = colour(h, i)
        xw = [float(r["X_wave_N"]) / 1e3 for r in rs]
        dx = [float(r["minus_dX_N"]) / 1e3 for r in rs]
        ax.plot(*closed(x, xw), "-", color=c, label="X_wave, %g deg" % h)
        ax.plot(*closed(x, dx), "--", color=c, label="-ΔX, %g deg" % h)
        e = eq.get(round(h, 6))
        if e and e.get("stable_xi_over_lambda") is not None:
            xs = e["stable_xi_over_lambda"]
            ax.plot([xs], [e["minus_dX_N"] / 1e3], "o", color=c)
            ax.annotate("stable ξ/λ = %.2f" % xs, (xs, e["minus_dX_N"] / 1e3), textcoords="offset points",
                        xytext=(6, 6 + 12 * i), color=c, fontsize=8)
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel("ξ/λ (G ahead of a crest)")
    ax.set_ylabel("force (kN)")
    ax.set_xlim(0, 1)
    ax.set_title("Longitudinal wave force and resistance (cf. paper Fig. 17)\n" + title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig17_quasi_steady_surge.png"), dpi=130)
    plt.close(fig)
    # Figure 18: N_wave and -N_steer.
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for i, (h, rs) in enumerate(sorted(heads.items())):
        x = [float(r["xi_over_lambda"]) for r in rs]
        c = colour(h, i)
        nw = [float(r["N_wave_Nm"]) / 1e3 for r in rs]
        ns = [float(r["minus_N_steer_Nm"]) / 1e3 for r in rs]
        ax.plot(*closed(x, nw), "-", color=c, label="N_wave, %g deg" % h)
        delta = summary.get("delta_max_deg")
        ax.plot(*closed(x, ns), "--", color=c,
                label="-N_steer (δ = %g°), %g deg" % (delta, h) if delta is not None else "-N_steer, %g deg" % h)
        e = eq.get(round(h, 6))
        if e and e.get("stable_xi_over_lambda") is not None:
            ax.axvline(e["stable_xi_over_lambda"], color=c, lw=0.8, ls=":")
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel("ξ/λ (G ahead of a crest)")
    ax.set_ylabel("yaw moment (kN m)")
    ax.set_xlim(0, 1)
    ax.set_title("Wave yaw moment and steering moment (cf. paper Fig. 18)\n" + title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig18_quasi_steady_yaw.png"), dpi=130)
    plt.close(fig)


def planes(rows):
    """(x key, fixed key, fixed value) of every plane the rows cover with two points or more."""
    out = []
    for x_key, fixed_key in (("lambda_over_L", "H_over_lambda"), ("H_over_lambda", "lambda_over_L")):
        xs = {}
        for r in rows:
            xs.setdefault(float(r[fixed_key]), set()).add(float(r[x_key]))
        out += [(x_key, fixed_key, f) for f, v in sorted(xs.items()) if len(v) >= 2]
    return out


def capture_intervals(boundaries, x_key, fixed_key, fixed):
    """(x, Fr_below, Fr_above) of each heading-0 boundary into surf-riding from a free-running
    label (none, marginal, overtaking) on the plane: the surf-riding onset of the sweep."""
    out = []
    for b in boundaries:
        if (b.get("kind") == "surf" and b.get("to") == "surf-riding" and b.get("from") in ("none", "marginal", "overtaking")
                and float(b["heading_deg"]) == 0 and abs(float(b[fixed_key]) - fixed) < 1e-9):
            out.append((float(b[x_key]), float(b["Fr_below"]), float(b["Fr_above"])))
    return out


def plot_thresholds(path, prefix, simulated=None, title="Surf-riding thresholds"):
    rows = [r for r in read_rows(path) if r["status"] == "ok"]
    sim = read_rows(simulated) if simulated else []
    written = []
    for x_key, fixed_key, fixed in planes(rows):
        rs = sorted((r for r in rows if abs(float(r[fixed_key]) - fixed) < 1e-9), key=lambda r: float(r[x_key]))
        fig, ax = plt.subplots(figsize=(6.5, 4.5))
        for field, style, label in (("Fr_celerity", "k:", "U = c"),
                                    ("Fr_saddle_node", "C1--", "saddle-node"),
                                    ("Fr_heteroclinic", "C0-", "heteroclinic (exact)"),
                                    ("Fr_melnikov", "C2-.", "Melnikov")):
            ax.plot([float(r[field]) for r in rs], [float(r[x_key]) for r in rs], style, label=label)
        for i, (x, lo, hi) in enumerate(capture_intervals(sim, x_key, fixed_key, fixed)):
            ax.errorbar([0.5 * (lo + hi)], [x], xerr=[[0.5 * (hi - lo)]], fmt="s", color="C3",
                        label="sweep: surf-riding begins" if i == 0 else None)
        ax.set_xlabel("Fr (calm-water speed of the jet setting)")
        ax.set_ylabel("λ/L" if x_key == "lambda_over_L" else "H/λ")
        ax.set_title("%s, %s = %g" % (title, "H/λ" if fixed_key == "H_over_lambda" else "λ/L", fixed), fontsize=9)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        name = "%s_%s_at_%s%g.png" % (prefix, "lambda" if x_key == "lambda_over_L" else "H",
                                      "H" if fixed_key == "H_over_lambda" else "lambda", fixed)
        fig.savefig(name, dpi=130)
        plt.close(fig)
        written.append(name)
    return written


def main(argv):
    if len(argv) >= 3 and argv[0] == "--thresholds":
        opts = {}
        rest = argv[3:]
        while rest:
            if rest[0] not in ("--simulated", "--title") or len(rest) < 2:
                print(__doc__, file=sys.stderr)
                return 2
            opts[rest[0]] = rest[1]
            rest = rest[2:]
        for name in plot_thresholds(argv[1], argv[2], opts.get("--simulated"),
                                    opts.get("--title", "Surf-riding thresholds")):
            print(name)
        return 0
    if len(argv) == 1:
        plot_quasi_steady(argv[0])
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
