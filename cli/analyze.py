"""``kbpaint analyze``: perception of a portrait photo, with its maps as pictures."""
from __future__ import annotations

from pathlib import Path

from .options import add_knowledge_options, add_workers_option, loading_kb, workers
from .perceive import add_photo_options, perceive


def run(args) -> int:
    from kbpaint.engine.files import Outputs, png_bytes
    from kbpaint.engine.perception.plan import plan_text
    from kbpaint.engine.perception.views import contact_sheet, views

    out: Path = args.output
    with Outputs([args.photo, *(args.bracket or [])]) as files:
        files.check(out, "-o", folder=True)
        with loading_kb(args, infer=False) as knowledge:  # the knowledge loads while the objects are found
            a = perceive(args, knowledge.parameters, workers(args))
        pictures = views(a)
        files.folder(out)
        files.add(out / "percepts.npz", a.bundle())
        files.add(out / "plan.yaml", plan_text(a.plan).encode())
        for name, img in pictures.items():
            files.add(out / f"{name}.png", png_bytes(img))
        files.add(out / "contact-sheet.png", png_bytes(contact_sheet(pictures)))
        files.commit()
    vp = a.plan["value_plan"]
    print(f"{out}/: percepts.npz ({len(a.percepts)} percepts, {a.rgb.shape[1]}x{a.rgb.shape[0]}), plan.yaml, "
          f"{len(pictures) + 1} pictures")
    print(f"  masses: shadow {vp['shares']['shadow']:.0%}, halftone {vp['shares']['halftone']:.0%}, "
          f"light {vp['shares']['light']:.0%} of the figure; key {vp['key']}, dominant {vp['dominant']}; "
          f"light {a.plan['colour']['light_temperature']}, centre of interest: {a.plan['centre_of_interest']['how']}")
    return 0


def register(sub) -> None:
    p = sub.add_parser("analyze", help="read a portrait photo into percepts, a plan and maps",
                       description="Perception: the painter's maps of a photo (gross and fine tone, objects, "
                                   "centre of interest, tone types, orientation, palette) and the percepts "
                                   "bundle DIR/percepts.npz that 'infer --percepts DIR' and 'paint --percepts DIR' "
                                   "read. The knowledge options set perception's parameters (perception.*).")
    add_photo_options(p)
    p.add_argument("-o", "--output", type=Path, required=True, metavar="DIR", help="folder for the results")
    add_workers_option(p)
    add_knowledge_options(p)
    p.set_defaults(func=run)
