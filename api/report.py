"""The researcher's report: one self-contained HTML file (no network, any browser) with
the photo, the painting and its layers, every percept, annotation and rule-firing map over
the photo with a legend, any pixel's trace, the value plan, the palettes and the critique.

:func:`report_data` gathers everything as plain data; :func:`report_html` puts it into
``report.html.in`` beside this module with its script (``report.js``) and styles
(``report.css``). Pictures are PNG data URIs; the maps are 8-bit grey PNGs that the page
colours itself. Every pixel's trace is computed in the page from the engine's inputs
(float32, deflated, exact) and the compiled knowledge (terms, rules, the sampled output
terms), the same arithmetic as :func:`kbpaint.engine.fuzzy.explain.trace`, so a click
shows what ``kbpaint infer --at X,Y`` prints.
"""
from __future__ import annotations

import base64
import html
import json
import re
import zlib
from importlib import resources

import numpy as np

#: The working size a report perceives at by default: every pixel's inputs go into the page.
LONG_SIDE = 512
#: Positions a term's name is shown at on a legend: where its membership peaks, on this many points.
LEGEND_POINTS = 201


def uri(png: bytes) -> str:
    """A PNG as a data URI, for an <img> that needs no file."""
    return "data:image/png;base64," + base64.b64encode(png).decode()


def _grey(values: np.ndarray, lo: float, hi: float) -> str:
    from kbpaint.engine.files import png_bytes

    v = (np.asarray(values, np.float64) - lo) / max(hi - lo, 1e-12)
    return uri(png_bytes(np.round(np.clip(np.nan_to_num(v), 0, 1) * 255).astype(np.uint8)))


def _term_positions(var) -> list[list]:
    """Each term's name at the point of the range where it peaks (for the legend)."""
    from kbpaint.engine.fuzzy.compiled import membership

    lo, hi = var.range
    x = np.linspace(lo, hi, LEGEND_POINTS)
    return [[name, float(x[int(np.argmax(membership(var, name, x)))])] for name in var.terms]


def _tree(expr) -> list:
    """A rule's antecedent as nested lists the page evaluates: ["is", var, term, hedges, negated],
    ["and", ...], ["or", ...], ["not", item]."""
    from kbpaint.engine.fuzzy.rule_text import And, Is, Not

    if isinstance(expr, Is):
        return ["is", expr.variable.text, expr.term.text, [h.text for h in expr.hedges], expr.negated]
    if isinstance(expr, Not):
        return ["not", _tree(expr.item)]
    return ["and" if isinstance(expr, And) else "or", *[_tree(i) for i in expr.items]]


def engine_data(inference) -> dict:
    """The compiled knowledge as the page's trace needs it."""
    from kbpaint.engine.fuzzy.explain import weak_support

    kb = inference.knowledge_base
    comp = kb.compiled
    inputs = [{"name": v.name, "range": list(v.range), "doc": v.doc or "",
               "terms": [{"name": n, "fn": t.function, "params": list(t.params)} for n, t in v.terms.items()]}
              for v in kb.inputs]
    rules = [{"id": r.id, "block": r.block, "text": r.text, "source": r.source, "why": r.why, "weight": r.weight,
              "ante": _tree(r.antecedent), "ops": comp.operators[i]} for i, r in enumerate(comp.rules)]
    outputs = []
    for name, plan in comp.outputs.items():
        outputs.append({"name": name, "range": list(plan.variable.range), "method": plan.method,
                        "aggregation": plan.aggregation, "default": plan.variable.default, "x": plan.x.tolist(),
                        "shapes": [{"label": s.label, "table": s.table.tolist()} for s in plan.shapes],
                        "contributions": [[r, s, imp] for r, s, imp in plan.contributions]})
    disabled = [{"id": r.id, "block": r.block, "text": r.text} for r in kb.knowledge.rules if not r.enabled]
    return {"inputs": inputs, "rules": rules, "outputs": outputs, "disabled": disabled,
            "weak_support": weak_support(kb)}


def _packed(arrays: list[np.ndarray]) -> str:
    """Arrays as float32, one after another, deflated and base64'd (the page inflates them)."""
    raw = b"".join(np.ascontiguousarray(a, np.float32).tobytes() for a in arrays)
    return base64.b64encode(zlib.compress(raw, 9)).decode()


def report_data(analysis, inference, annotations, strokes, painting: np.ndarray, layers: list[np.ndarray],
                checks: list, *, title: str) -> dict:
    """Everything the page shows, as plain data."""
    from kbpaint.engine.files import png_bytes
    from kbpaint.engine.fuzzy import explain

    kb = inference.knowledge_base
    variables = kb.knowledge.variables
    h, w = inference.shape
    firing_png = {}
    summary = explain.summary(inference, each=lambda rid, a: firing_png.__setitem__(rid, _grey(a.reshape(h, w), 0, 1)))
    maps = []
    for name in sorted(analysis.percepts):
        a = np.asarray(analysis.percepts[name])
        if a.shape != (h, w):
            continue
        var = variables.get(name)
        lo, hi = var.range if var else (float(np.nanmin(a)), float(np.nanmax(a)))
        maps.append({"group": "percepts", "name": name, "png": _grey(a, lo, hi), "lo": lo, "hi": hi,
                     "doc": (var.doc if var else "") or "", "terms": _term_positions(var) if var else []})
    for name in sorted(annotations.values):
        var = variables.get(name)
        a = annotations.values[name]
        lo, hi = var.range if var else (0.0, 1.0)
        maps.append({"group": "annotations", "name": name, "png": _grey(a, lo, hi), "lo": lo, "hi": hi,
                     "doc": (var.doc if var else "the value the painting gives each pixel, 0 black .. 1 white") or "",
                     "terms": _term_positions(var) if var else []})
    by_id = {r["id"]: r for r in summary["rules"]}
    for rule in kb.rules:
        s = by_id[rule.id]
        maps.append({"group": "rules", "name": rule.id, "png": firing_png[rule.id], "lo": 0,
                     "hi": 1, "doc": rule.text, "terms": [], "share": s["share"], "mean": s["mean"], "max": s["max"],
                     "block": rule.block, "source": rule.source or "", "why": rule.why or ""})
    rules_of = {r.id: i for i, r in enumerate(kb.rules)}
    stroke_data = []
    long = max(strokes.width, strokes.height)
    for s in strokes.strokes:
        stroke_data.append({"id": s.id, "layer": s.layer, "brush": s.brush,
                            "nodes": np.round(s.nodes * long, 1).ravel().tolist(),
                            "width": round(float(np.max(s.widths)) * long, 2),
                            "colour": "#%02x%02x%02x" % tuple(int(round(255 * c)) for c in s.colour),
                            "rules": [rules_of[r] for r in s.rules if r in rules_of]})
    exact = [o.name for o in kb.outputs if kb.compiled.outputs[o.name].method != "sampled_centroid"]
    plan = annotations.meta.get("value_plan", {})
    from kbpaint.engine.files import colour_map

    return {
        "lut": colour_map(np.arange(256) / 255.0).reshape(256, 3).tolist(),   # the maps' colours: viridis
        "title": title, "width": w, "height": h, "style": annotations.meta.get("style") or "default",
        "photo": uri(png_bytes(np.round(np.clip(analysis.rgb, 0, 1) * 255).astype(np.uint8))),
        "painting": uri(png_bytes(painting)), "layers": [uri(png_bytes(layer)) for layer in layers],
        "ground": "#%02x%02x%02x" % tuple(int(round(255 * c)) for c in strokes.ground),
        "maps": maps, "engine": engine_data(inference),
        "inputs": _packed([inference.inputs[v.name].reshape(h, w) for v in kb.inputs]),
        # outputs that the page does not defuzzify itself (not sampled centroids): the engine's values
        "exact_outputs": exact, "exact": _packed([inference.outputs[n].reshape(h, w) for n in exact]),
        "strokes": stroke_data,
        "value_plan": plan.get("text", ""), "notes": list(analysis.notes), "perception": analysis.describe(),
        "palettes": {k: ["#%02x%02x%02x" % tuple(int(round(255 * c)) for c in col) for col in v]
                     for k, v in annotations.palettes.items()},
        "critique": [c.as_dict() for c in checks],
        "outputs_summary": [{k: o[k] for k in ("name", "mean", "weak_samples", "default")} for o in summary["outputs"]],
    }


def report_html(data: dict) -> str:
    """The page: the template with its styles, script and data put in."""
    here = resources.files("kbpaint")
    parts = {"TITLE": html.escape(data["title"]), "CSS": (here / "report.css").read_text(encoding="utf-8"),
             "DATA": json.dumps(data, separators=(",", ":")).replace("</", "<\\/"),
             "JS": (here / "report.js").read_text(encoding="utf-8")}
    return re.sub(r"@(TITLE|CSS|DATA|JS)@", lambda m: parts[m[1]], (here / "report.html.in").read_text(encoding="utf-8"))


def report_page(painting, checks: list, *, title: str, compare: dict | None = None) -> str:
    """The report of a :class:`kbpaint.Painting` painted from a photo (its analysis and inference
    kept), with ``checks`` from the critique and, optionally, a comparison's section."""
    from kbpaint.renderer.raster import layer_images

    data = report_data(painting.analysis, painting.inference, painting.annotations, painting.strokes, painting.image,
                       layer_images(painting.strokes, max(painting.annotations.shape)), checks, title=title)
    if compare is not None:
        data["compare"] = compare
    return report_html(data)
