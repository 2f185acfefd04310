"""The HTML of the main job's page (pvpython/report.py draws the plots and measures)."""
import datetime
import html
import os

# What the paper says (docs/method.md section 4), per group.
CLAIMS = {
    "dam_break": "I-SPH(2) runs through the violent impact on the far wall (the SPH(2) "
                 "operators without the surface improvements break near the surface).",
    "martin_moyce": "(not a claim of the paper: the experiment isph2 checks its dam break "
                    "against)",
    "rotating_square": "Without the improvement (Marrone's detection alone) the square breaks "
                       "right after t = 1.32 s; with it (det L <= 0.6 added) it runs long.",
    "solitary_wave": "The conventional scheme loses wave height and speed as the wave travels; "
                     "I-SPH(2) keeps them (it conserves energy better).",
}
TITLES = {"dam_break": "1. Dam break: the paper's tank, through the impact on the far wall",
          "martin_moyce": "1b. Dam break against the experiment (Martin & Moyce 1952)",
          "rotating_square": "2. Rotating square",
          "solitary_wave": "3. Solitary wave"}
HEADERS = {
    "dam_break": ["run", "outcome", "front at the far wall", "total energy change"],
    "martin_moyce": ["run", "outcome", "reference points reached (T <= 3)",
                     "mean |front error|", "largest |front error|"],
    "rotating_square": ["run", "outcome", "break-up: largest speed > 2x the corners'",
                        "kinetic energy off by > 1 %",
                        "detached at t = 1 s", "detached at the end"],
}


# The share of detached surface particles the validation test allows the rotating square
# (ctest -L validation -R rotating_square, tests/validation/check_observables.py).
DETACHED_LIMIT = 2.0


def verdict(group, facts):
    """(reproduced?, the rule, a caveat): a fixed rule on this run's numbers."""
    if group == "dam_break":
        f = facts.get("isph2", {})
        v = facts.get("sph2_without_surface_improvements", {})
        ok = not f.get("stopped") and f.get("hit") is not None and bool(v.get("stopped"))
        return ok, ("I-SPH(2) reaches the end of the run without a numerical failure and its "
                    "front reaches the far wall; the SPH(2) operators without the surface "
                    "improvements stop on a numerical failure"), ""
    if group == "rotating_square":
        f, v = facts.get("isph2", {}), facts.get("isph2_without_detL", {})
        isph2_ok = not f.get("stopped") and f.get("broke") is None
        broke = v.get("stopped") or v.get("broke") is not None
        caveat = ""
        if f.get("detached_end", 0.0) > DETACHED_LIMIT:
            caveat = ("but %.1f %% of I-SPH(2)'s particles are detached from the surface at "
                      "the end (the validation test allows %g %%)" % (f["detached_end"],
                                                                      DETACHED_LIMIT))
        return isph2_ok and broke, (
            "I-SPH(2) runs to the end without breaking up (its largest speed stays below "
            "twice the corners'), and the variant without det L breaks up or stops"), caveat
    if group == "solitary_wave":
        f, c = facts.get("isph2", {}), facts.get("conventional", {})
        a, b = f.get("retention"), c.get("retention")
        ok = a is not None and b is not None and a >= 0.95 and b < a
        return ok, ("I-SPH(2)'s crest keeps at least 0.95 of its first gauge's height to the "
                    "last gauge, conventional's keeps less"), ""
    return None, "", ""


def table(header, rows):
    out = ["<table><tr>" + "".join("<th>%s</th>" % html.escape(h) for h in header) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join("<td>%s</td>" % html.escape(str(c)) for c in r) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def media(out, meta):
    parts = []
    for sub in meta.get("rendered", []):
        what = "speed" if sub.endswith("velocity") else "pressure (pressure visualiser)"
        parts.append('<figure><img src="%s/compare.gif" width="640"><figcaption>%s: '
                     '<a href="%s/compare.mp4">MP4</a>, <a href="%s/frames/">frames</a>, '
                     'ParaView state <code>%s/compare.pvsm</code></figcaption></figure>'
                     % (sub, what, sub, sub, sub))
    return "\n".join(parts)


def settings(meta):
    rows = []
    for r in meta["runs"]:
        rows.append([r["group"] + "/" + r["name"], r["command"], r["fluid_particles"],
                     "%.1f s" % r["wall_seconds"], r["dir"] + "/view.py"])
    return table(["run", "command (after the build)", "fluid particles", "wall time",
                  "ParaView script"], rows)


def page(meta, sections, out):
    head = ("<!DOCTYPE html><html><head><meta charset='utf-8'><title>isph2: the paper's "
            "results</title><style>body{font-family:sans-serif;max-width:1100px;margin:auto;"
            "padding:1em} table{border-collapse:collapse;margin:0.5em 0} td,th{border:1px solid"
            " #bbb;padding:3px 8px;font-size:90%} .yes{color:#060;font-weight:bold}"
            " .no{color:#a00;font-weight:bold} code{font-size:90%}</style></head><body>")
    body = ["<h1>isph2: the paper's three results, side by side</h1>",
            "<p>I-SPH(2) (Shirakami, Fujioka &amp; Asai) against conventional ISPH, as run by "
            "<code>sh scripts/main.sh</code> on %s. <b>Coarse resolutions</b>%s: the "
            "paper's are 5 mm (commands at the end). I-SPH(2) and its variants run as the "
            "paper ran them, without isph2's default noise damping (<code>--set "
            "scheme.noise_damping=0</code>; docs/projection_stability.md). %d simulations, %d "
            "at a time, one thread each: %.0f s.</p>" % (
                datetime.datetime.now().strftime("%Y-%m-%d %H:%M"),
                " (<b>--tiny</b>: a test run, far too coarse to read anything from)"
                if meta.get("tiny") else "",
                len(meta["runs"]), meta.get("jobs", 1), meta.get("simulation_seconds", 0))]
    glance = []
    for group in ("dam_break", "rotating_square", "solitary_wave"):
        if group in sections:
            ok, rule, caveat = verdict(group, sections[group][2])
            word = ("reproduced, " + caveat if caveat else "reproduced") if ok \
                else "not reproduced"
            glance.append("<tr><td>%s</td><td>%s</td><td class='%s'>%s</td><td>%s</td></tr>" % (
                html.escape(TITLES[group][3:]), html.escape(CLAIMS[group]),
                "yes" if ok and not caveat else "no", html.escape(word), html.escape(rule)))
    if glance:
        body.append("<h2>At a glance</h2><table><tr><th>case</th><th>the paper</th><th>here"
                    "</th><th>rule</th></tr>%s</table>" % "".join(glance))
    for group in ("dam_break", "martin_moyce", "rotating_square", "solitary_wave"):
        if group not in sections:
            continue
        s = sections[group]
        body.append("<h2>%s</h2><p><i>The paper:</i> %s</p>" % (
            html.escape(TITLES[group]), html.escape(CLAIMS[group])))
        if group == "dam_break":
            body.append(media(out, meta))
        body.append('<img src="%s" width="1000">' % s[0])
        shots = [r for r in meta["runs"] if r["group"] == group and r.get("last_state")]
        if shots:
            body.append("<p>" + " ".join(
                '<figure style="display:inline-block;margin:0"><img src="%s" width="330">'
                "<figcaption>%s, last state (t = %s)</figcaption></figure>" % (
                    r["last_state"], html.escape(r["name"]), html.escape(r["end_text"]))
                for r in shots) + "</p>")
        header = HEADERS.get(group) or (["run", "outcome"] + ["crest H/H0 at " + g for g in s[3]]
                                        + ["last / first gauge"])
        body.append(table(header, s[1]))
    body.append("<h2>Settings</h2><p>Every run, as run (the case file plus these overrides; "
                "each run's <code>case.toml</code> holds the full case). A ParaView user opens "
                "a run with <code>paraview --script=RUN/view.py</code>.</p>")
    body.append(settings(meta))
    body.append("<h2>The paper's resolution</h2><ul>%s</ul>" % "".join(
        "<li><code>%s</code></li>" % html.escape(c)
        for g, c in sorted(meta.get("paper_commands", {}).items())))
    return head + "\n".join(body) + "</body></html>\n"
