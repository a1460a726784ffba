"""Observed convergence of the slope study's measures, and whether a rock effect is resolved.

A run's identity across resolutions is (scheme, angle, seed, coupling): a seeded placement is the
same rocks at every dp (tools/study_cases.py places them in metres), so its series over dp is a
convergence series. The grid placement is not (the grid is laid in particles), and is kept as a
series of its own under seed "".

  from talus_tools import convergence
  s = convergence.series(rows, "P1w_R")           # {(scheme, angle, seed, coupling): {dp: value}}
  convergence.estimate(s[key])                    # the finest value's error, and how it was got

The error of the finest value f3, with f1, f2, f3 at dp 4h, 2h, h:
- three resolutions, monotone: the observed order p = ln(|f1 - f2| / |f2 - f3|) / ln 2, and the
  Richardson estimate |f3 - f2| / (2^p - 1) (Roache 1998);
- otherwise (two resolutions, or an order that is not positive): |f3 - f2|, the first-order
  estimate, which is the Richardson one at p = 1.
A rock effect is resolved at a dp when |X - N| exceeds the effect's own error estimate plus the
placement spread (the ensemble's sample standard deviation) there. numpy is not needed.
"""
import math

KEY = ("scheme", "angle_deg", "seed", "rock_stress")


def observed_order(f1, f2, f3, ratio=2.0):
    """The order p of f1, f2, f3 at spacings ratio^2 h, ratio h, h; None unless the changes have
    one sign and are not zero."""
    d12, d23 = f1 - f2, f2 - f3
    if d12 == 0 or d23 == 0 or (d12 > 0) != (d23 > 0):
        return None
    return math.log(abs(d12) / abs(d23)) / math.log(ratio)


def estimate(by_dp, ratio=2.0):
    """(finest dp, its value, error estimate, method) of a {dp: value} series; the error is None
    with one resolution. Spacings must halve (ratio 2) from one dp to the next."""
    dps = sorted(by_dp, reverse=True)
    f = [by_dp[d] for d in dps]
    if len(f) == 1:
        return dps[-1], f[-1], None, "one resolution"
    for a, b in zip(dps, dps[1:]):
        if not math.isclose(a / b, ratio, rel_tol=1e-6):
            raise ValueError("resolutions %s do not halve" % dps)
    if len(f) >= 3:
        p = observed_order(f[-3], f[-2], f[-1], ratio)
        if p is not None and p > 0:
            return dps[-1], f[-1], abs(f[-1] - f[-2]) / (ratio ** p - 1.0), "Richardson, p = %.2f" % p
    return dps[-1], f[-1], abs(f[-1] - f[-2]), "last change"


def series(rows, measure):
    """{identity: {dp: value}} of one measure over the rows (dicts of a study measures CSV)."""
    out = {}
    for r in rows:
        k = (str(r["scheme"]), "%g" % float(r["angle_deg"]), str(r.get("seed", "") or ""),
             str(r.get("rock_stress", "") or ""))
        out.setdefault(k, {})[float(r["dp"])] = float(r[measure])
    return out


def n_reference(rows, measure, fallback=False):
    """{(angle, dp): (N's value, the dp it was run at)} for every angle and dp of the rows. N is
    the run without rocks of that angle and dp; with fallback, where there is none, the finest N
    of that angle that is coarser (for a slope whose rock-free answer has converged, which the
    caller states)."""
    s = series(rows, measure)
    n_runs = {}
    for k, by in s.items():
        if k[0] == "N":
            for dp, v in by.items():
                n_runs[(k[1], dp)] = (v, dp)
    out = dict(n_runs)
    if fallback:
        for k, by in s.items():
            for dp in by:
                if (k[1], dp) not in out:
                    coarser = [d for (a, d) in n_runs if a == k[1] and d > dp]
                    if coarser:
                        out[(k[1], dp)] = n_runs[(k[1], min(coarser))]
    return out


def rock_effect(rows, measure, fallback=False):
    """{identity of a rock run: {dp: X - N}}: each rock run against the run without rocks of its
    angle and dp (n_reference), in the measure's units. Runs without an N are left out."""
    s = series(rows, measure)
    ref = n_reference(rows, measure, fallback)
    out = {}
    for k, by in s.items():
        if k[0] == "N":
            continue
        d = {dp: v - ref[(k[1], dp)][0] for dp, v in by.items() if (k[1], dp) in ref}
        if d:
            out[k] = d
    return out


def sample_sd(values):
    """Sample standard deviation (n - 1); None below two values."""
    if len(values) < 2:
        return None
    m = sum(values) / len(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


def verdicts(rows, measure, fallback=False):
    """One dict per (scheme, angle, coupling, dp) of rock runs: n placements (the grid and the
    seeds alike), the mean effect X - N, its spread over placements, its error estimate (the
    mean over the seeded placements that have a coarser run of the same rocks; None where none
    has) and whether |effect| exceeds error + spread ("resolved"), cannot be told ("unknown": no
    error estimate; "unknown (no spread)": one placement here and at every coarser dp) or does
    not. Where one placement ran at a dp, the spread is that of the nearest coarser dp with two
    or more, and spread_dp names it."""
    eff = rock_effect(rows, measure, fallback)
    ref = n_reference(rows, measure, fallback)
    errs = {}
    for k, by in eff.items():
        if not k[2]:
            continue  # the grid is other rocks at each dp: no convergence series
        for dp in by:
            sub = {d: v for d, v in by.items() if d >= dp - 1e-12}
            if len(sub) >= 2:
                errs.setdefault((k[0], k[1], k[3], dp), []).append(estimate(sub)[2])
    groups = {}
    for k, by in eff.items():
        for dp, v in by.items():
            groups.setdefault((k[0], k[1], k[3], dp), []).append(v)
    sds = {g: sample_sd(v) for g, v in groups.items()}
    out = []
    for g in sorted(groups, key=lambda g: (g[0], float(g[1]), g[2], -g[3])):
        vals = groups[g]
        mean = sum(vals) / len(vals)
        sd, sd_dp = sds[g], g[3]
        if sd is None:
            # One placement says nothing of the scatter between placements: the spread of the
            # nearest coarser dp that has two or more stands in for it.
            coarser = sorted(h[3] for h in sds if h[:3] == g[:3] and h[3] > g[3] and sds[h] is not None)
            if coarser:
                sd_dp = coarser[0]
                sd = sds[g[:3] + (sd_dp,)]
        e = errs.get(g)
        err = sum(e) / len(e) if e else None
        if err is None:
            verdict = "unknown"
        elif sd is None:
            verdict = "unknown (no spread)"
        else:
            verdict = "resolved" if abs(mean) > err + sd else "not resolved"
        n_value, n_dp = ref[(g[1], g[3])]
        out.append(dict(scheme=g[0], angle_deg=g[1], rock_stress=g[2], dp=g[3], n=len(vals),
                        effect=mean, spread=sd, spread_dp=sd_dp if sd is not None else None, error=err,
                        verdict=verdict, n_value=n_value, n_dp=n_dp))
    return out
