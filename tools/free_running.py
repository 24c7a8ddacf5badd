#!/usr/bin/python3
"""Free-running resistance study (docs/free-running.md): the table.

  /usr/bin/python3 tools/free_running.py OUT_DIR
      Collects every OUT_DIR/<case>/free_<k>/ with its partner prescribed_<k>/ into
      OUT_DIR/free_running.csv and OUT_DIR/free_running.md: thrust, concentration, steady
      speed, R_ow, R_ice = T - R_ow(V), the partner's mean ice force, their deviation, and the
      FSICR brash-channel resistance (fsicr_brash_channel below) for comparison.

Every resistance figure comes from periship's own summary.json (its ship::ResistanceModel); this
script only tabulates (and evaluates the FSICR formula for comparison).
"""
import csv
import math
import sys
from pathlib import Path

from periship_results import Run

STEADY_INERTIA_FRACTION = 0.05  # |(m + a_x) dV/dt| / R_ice below this: the speed is steady
CHECK_A_TOLERANCE = 0.15        # the check of free running against prescribed speed


def fsicr_brash_channel(beam, length, draft, waterline_bow_area, parallel_length, alpha_deg, phi2_deg, h_m):
    """Resistance in a brash-ice channel of mid-channel thickness h_m (m), at 5 kn, N.

    The Finnish-Swedish Ice Class Rules' formula (Riska, Wilhelmson, Englund, Leiviska 1997,
    "Performance of merchant vessels in ice in the Baltic", Winter Navigation Research Board
    report 52; Traficom/TRAFI "Guidelines for the calculation of propulsion power requirements",
    TRAFI/31298/03.04.01.00/2010) with C1 = C2 = 0 (classes IA, IB, IC):
      R_CH = C3 C_mu (H_F + H_M)^2 (B + C_psi H_F) + C4 L_PAR H_F^2 + C5 (L T / B^2)^3 A_wf / L
      C3 = 845 kg/(m^2 s^2), C4 = 42 kg/(m^2 s^2), C5 = 825 kg/s^2,
      H_F = 0.26 + (H_M B)^0.5, psi = atan(tan phi2 / sin alpha),
      C_mu = 0.15 cos phi2 + sin psi sin alpha >= 0.45, C_psi = 0.047 psi - 2.115 (0 if psi <= 45 deg),
      (L T / B^2)^3 held within [5, 20].
    """
    alpha, phi2 = math.radians(alpha_deg), math.radians(phi2_deg)
    psi = math.atan2(math.tan(phi2), math.sin(alpha)) if phi2_deg < 90.0 else math.pi / 2
    c_mu = max(0.45, 0.15 * math.cos(phi2) + math.sin(psi) * math.sin(alpha))
    psi_deg = math.degrees(psi)
    c_psi = 0.047 * psi_deg - 2.115 if psi_deg > 45.0 else 0.0
    h_f = 0.26 + math.sqrt(h_m * beam)
    shape = min(20.0, max(5.0, (length * draft / beam ** 2) ** 3))
    return (845.0 * c_mu * (h_f + h_m) ** 2 * (beam + c_psi * h_f) + 42.0 * parallel_length * h_f ** 2
            + 825.0 * shape * waterline_bow_area / length)


def wigley_fsicr_inputs(length, beam, draft):
    """FSICR's hull inputs for the Wigley hull y = B/2 (1 - (2x/L)^2)(1 - (z/T)^2): no parallel
    midbody; the bow waterplane (x > 0) is half of 2/3 L B; at y = B/4 the waterline's slope is
    4 B x / L^2 with x = L / (2 sqrt 2) (alpha), and the buttock is vertical at the waterline
    (phi2 = 90 deg)."""
    x = length / (2.0 * math.sqrt(2.0))
    alpha = math.degrees(math.atan(4.0 * beam * x / length ** 2))
    return dict(beam=beam, length=length, draft=draft, waterline_bow_area=length * beam / 3.0,
                parallel_length=0.0, alpha_deg=alpha, phi2_deg=90.0)


def table(out_dir):
    out = Path(out_dir)
    rows = []
    for free in sorted(out.glob("*/free_*")):
        run = Run(free)
        if not run.finished:
            print(f"free_running.py: {free} is unfinished, left out", file=sys.stderr)
            continue
        partner = free.parent / free.name.replace("free_", "prescribed_")
        s, resolved = run.summary, run.case
        r = s["resistance"]
        conc, thick = resolved["bodies"][0]["concentration"], resolved["bodies"][0]["thickness"]
        ship = s["ship"]
        row = dict(case=free.parent.name, run=free.name, concentration=conc,
                   thrust_N=r["window_mean_thrust_N"], start_speed_m_per_s=resolved["ship"]["speed"],
                   steady_speed_m_per_s=r["window_mean_speed_m_per_s"], speed_slope_m_per_s2=r["window_speed_slope_m_per_s2"],
                   inertia_fraction=r["inertia_fraction"], open_water_N=r["open_water_resistance_N"],
                   ice_resistance_N=r["ice_resistance_N"], free_mean_ice_force_N=-r["window_mean_ice_force_x_N"],
                   surge_balance_residual_N=r["surge_balance_residual_N"], window_complete=r["window_complete"],
                   free_wall_s=s["wall_time_s"], mass_kg=ship["mass_kg"])
        if partner.is_dir() and Run(partner).finished:
            ps = Run(partner).summary
            pr = ps["resistance"]
            row["prescribed_speed_m_per_s"] = pr["window_mean_speed_m_per_s"]
            row["prescribed_mean_ice_force_N"] = pr["ice_resistance_N"]
            row["deviation"] = row["ice_resistance_N"] / pr["ice_resistance_N"] - 1.0
            row["prescribed_wall_s"] = ps["wall_time_s"]
        # FSICR for the case's Wigley hull, with the rubble's mean thickness C h as the brash
        # thickness H_M (a single layer of floes is not a brash channel: docs/free-running.md).
        hull = resolved["ship"]["hull"]
        hull_inputs = wigley_fsicr_inputs(hull["length"], hull["breadth"], resolved["ship"]["draft"])
        row["fsicr_N"] = fsicr_brash_channel(**hull_inputs, h_m=conc * thick)
        rows.append(row)
    if not rows:
        sys.exit(f"free_running.py: no free_* runs under {out}")
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(out / "free_running.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    lines = ["| C | thrust (N) | V start (m/s) | V steady (m/s) | (m+a)dV/dt / R_ice | R_ow (N) | R_ice = T - R_ow (N) "
             "| free run's own mean ice load (N) | prescribed at V: mean ice force (N) | deviation | FSICR R_CH (N) "
             "| steady | check (a) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        dev = r.get("deviation", float("nan"))
        steady = r["window_complete"] and abs(r["inertia_fraction"]) < STEADY_INERTIA_FRACTION
        if "deviation" not in r:
            check = "no partner"
        else:
            check = ("pass" if abs(dev) <= CHECK_A_TOLERANCE else "FAIL") + ("" if steady else " (not steady)")
        lines.append(f"| {r['concentration']:.1f} | {r['thrust_N']:.0f} | {r['start_speed_m_per_s']:.3f} | "
                     f"{r['steady_speed_m_per_s']:.3f} | {r['inertia_fraction']:+.3f} | {r['open_water_N']:.1f} | "
                     f"{r['ice_resistance_N']:.0f} | {r['free_mean_ice_force_N']:.0f} | "
                     f"{r.get('prescribed_mean_ice_force_N', float('nan')):.0f} | "
                     f"{100 * dev:+.1f} % | {r['fsicr_N']:.0f} | {'yes' if steady else 'NO'} | "
                     f"{check} |")
    (out / "free_running.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main(argv):
    if len(argv) != 1:
        sys.exit(__doc__)
    table(argv[0])


if __name__ == "__main__":
    main(sys.argv[1:])
