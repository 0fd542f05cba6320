# The facts of docs/painter-knowledge.md §1-§8, in our words, with the rules that encode each one, or the
# reason none does. `kbpaint rules coverage` turns this into docs/coverage.md.
facts:
  # §1 Tone comes first
  - {id: tone-first, section: §1, fact: "Value matters most, then proportion, then colour.", not_encoded: "An ordering of the pipeline, not of pixels: perception computes value first and the renderer picks a stroke's colour from its value (docs/renderer.md)."}
  - {id: squint-masses, section: §1, fact: "Painters squint and sample tone at an adaptive mass size, large masses first.", not_encoded: "Perception squints (guided filter at the mass size) and the renderer paints coarse to fine; no per-pixel rule is needed."}
  - {id: colour-from-tone, section: §1, fact: "A stroke's colour is chosen from its tone: value first, then any colour of that value.", rules: [light-keeps-its-value, halftone-keeps-its-value]}
  - {id: six-tone-types, section: §1, fact: "Six tone types: light, halftone, shadow, cast shadow, reflected light, highlight.", rules: [light-keeps-its-value, halftone-keeps-its-value, shadow-side-darker, cast-shadows-are-hard, reflected-light-stays-dark, highlight-opposes-the-light]}
  - {id: three-gross-masses, section: §1, fact: "The head is first painted in three gross masses: light, halftone, shadow.", not_encoded: "Perception's gross tone map (multi-Otsu on squinted values); the renderer's first layer paints them."}
  - {id: nine-values, section: §1, fact: "Finer gradations, about nine values, sit inside the masses and know their mass.", not_encoded: "Perception's fine tone map nests nine classes in the three masses, and the painted value is laid in nine steps, three per mass (engine/painted.py; both tested)."}
  - {id: keys, section: §1, fact: "High, middle and low key paintings use different parts of the value scale.", not_encoded: "A style decision: the low-key style adds low-key-darkens-away-from-the-light; perception names the key of the photo."}
  - {id: no-borrowing, section: §1, fact: "Light and shadow do not borrow values from each other.", rules: [light-keeps-its-value, halftone-keeps-its-value]}
  - {id: shadow-forty-percent, section: §1, fact: "The shadow side of a face is about 40% darker than the lit side.", rules: [shadow-side-darker, planes-turned-from-the-light-darker]}
  - {id: unequal-dominant-value, section: §1, fact: "One of dark, middle, light dominates; the other two together cover less than half of it.", not_encoded: "An area balance of the whole painting, not a per-pixel rule: the image-wide step after the rules (engine/painted.py) remaps the painted values monotonically so that the dominant group covers value_plan.dominance (80%) of the picture where values within value_plan.massing_reach allow it, and the renderer keeps each stroke inside its value mass (the painting's share is checked by kbpaint critique, tested)."}
  # §2 Colour
  - {id: temperature-first, section: §2, fact: "Colour follows tone; the most important colour rule is temperature.", rules: [warm-light-warms-the-lights, warm-light-cools-the-shadows]}
  - {id: warm-light-cool-shadow, section: §2, fact: "Light gives its temperature; shadow takes the opposite: warm light, cool shadows.", rules: [warm-light-warms-the-lights, warm-light-cools-the-shadows]}
  - {id: cool-light-warm-shadow, section: §2, fact: "Cool light, warm shadows.", rules: [cool-light-cools-the-lights, cool-light-warms-the-shadows]}
  - {id: unequal-temperature, section: §2, fact: "Warm and cool never appear in equal amounts.", rules: [halftone-between]}
  - {id: grey-with-complement, section: §2, fact: "To darken, grey a colour with its complement rather than adding black.", rules: [grey-the-shadows]}
  - {id: vibrating-colour, section: §2, fact: "A warm colour next to its cool version makes the colour vibrate.", rules: [vivid-colour-pushed]}
  - {id: dominant-colour, section: §2, fact: "A painting has a dominant colour; an overly cool canvas wants a few warm spots, a hot one a small cool area.", not_encoded: "Perception's plan names the dominant colour; placing compensating spots is an image-wide decision (open)."}
  - {id: palette-harmonies, section: §2, fact: "Palettes are decided before painting: analogous and complementary harmonies, discords sparingly.", rules: [analogous-colours-kept, complement-greyed-away-from-centre, complement-accent-at-centre, discords-sparingly]}
  - {id: munsell, section: §2, fact: "Munsell's five principal hues shift complements; complements intensify each other; greying a complement lets you use more of it.", rules: [complement-greyed-away-from-centre, complement-accent-at-centre]}
  - {id: highlights-last-opposite, section: §2, fact: "Highlights come last, opposite in temperature to the light, only where they really are, sparingly.", rules: [highlight-opposes-the-light, highlight-opposes-a-cool-light, no-highlight-elsewhere]}
  # §3 Shadows and the core
  - {id: shadow-no-detail, section: §3, fact: "No texture, no detail and no strong colour in shadows.", rules: [no-detail-in-shadow, grey-the-shadows, quiet-shadows-keep-their-colour]}
  - {id: shadow-softer-narrower, section: §3, fact: "Shadows have softer edges and a narrower value range than the light.", rules: [soft-shadow-edges]}
  - {id: gradual-turn-soft-edge, section: §3, fact: "The more gradually a form turns, the softer and wider its shadow edge; the nose is sharper.", rules: [soft-shadow-edges, sharper-where-the-form-turns-abruptly]}
  - {id: cast-shadow-hard, section: §3, fact: "Cast shadows have hard edges nearest the casting object; form shadows are soft.", rules: [cast-shadows-are-hard, soft-shadow-edges]}
  - {id: down-planes-pick-colour, section: §3, fact: "Planes turning down pick up the colour of background or clothing in their shadows.", rules: [down-planes-borrow-colour, other-shadows-keep-their-colour]}
  - {id: reflected-light-dark, section: §3, fact: "Reflected light lightens a shadow slightly; keep it darker than it looks.", rules: [reflected-light-stays-dark]}
  - {id: core-strongest-colour, section: §3, fact: "The core, where the form turns, has the truest colour; painters put their strongest colour there.", rules: [strongest-colour-in-the-core, core-where-halftone-meets-shadow, no-core-in-the-light]}
  # §4 Shapes and edges
  - {id: diagonals, section: §4, fact: "Verticals and horizontals read as static, diagonals as movement: strengthen the diagonals.", not_encoded: "A compositional choice over stroke directions; the planner does not weigh directions yet."}
  - {id: lost-equal-values, section: §4, fact: "An edge is lost where the two shapes have equal value, found where the values differ.", rules: [equal-values-lose-the-edge, found-where-values-differ]}
  - {id: sharpest-at-centre, section: §4, fact: "The eye jumps to sharp edges: the sharpest belong at the centre of interest, with a strong value shift.", rules: [sharp-at-centre]}
  - {id: photos-too-sharp, section: §4, fact: "Photographs give false edge readings: everything too sharp.", rules: [soft-away-from-centre, background-edges-soften]}
  - {id: edge-plan, section: §4, fact: "An edge plan tells the story: the nose's hard cast shadow against the soft bridge and cheek.", rules: [cast-shadows-are-hard, soft-shadow-edges, sharp-turns-of-the-planes-found]}
  # §5 Working from photographs
  - {id: depth-of-field, section: §5, fact: "Everything is in focus in a photo: there is no centre of interest.", rules: [detail-at-centre, less-detail-far-away]}
  - {id: value-clumping, section: §5, fact: "The camera crushes darks and lights; painters stretch the middle and find subtle colour and detail in the darks, never in both.", rules: [lift-crushed-darks-near-centre, quiet-shadow-colour-kept]}
  - {id: distortion, section: §5, fact: "Photographs distort colour and perspective.", not_encoded: "Handled before the rules: perception's pre-crop and pre-distortion options."}
  - {id: create-centre, section: §5, fact: "The painter must create the centre of interest.", rules: [detail-at-centre, sharp-at-centre]}
  # §6 Centre of interest
  - {id: personality, section: §6, fact: "A chosen centre of interest (a smirk, a gaze) carries the sitter's personality.", rules: [eyes-and-lips-get-detail, features-drawn-at-centre, detail-at-centre]}
  - {id: edges-lead-to-centre, section: §6, fact: "Less sharp edges lead the eye towards the centre; softest where the eye should glide.", rules: [soft-away-from-centre, found-where-values-differ]}
  - {id: away-reduce, section: §6, fact: "Away from it: soften edges, reduce contrast, brightness and detail, leave out intense colour.", rules: [soft-away-from-centre, less-detail-far-away, far-values-recede, quiet-colour-far-away, features-keep-their-colour]}
  # §7 Brush strokes
  - {id: follow-the-plane, section: §7, fact: "The form guides the stroke: paint in the direction of the surface plane.", rules: [long-strokes-along-clear-forms, medium-strokes-on-skin]}
  - {id: opposing-strokes, section: §7, fact: "Strokes all one way are monotonous: break them with strokes in roughly the opposite direction.", rules: [break-monotony-on-skin, scattered-structure-few-opposing]}
  - {id: choppy-clothes-background, section: §7, fact: "Clothing and background may be choppy and aggressive, unlike a painterly face.", rules: [choppy-clothes, choppy-busy-background]}
  - {id: lift-and-press, section: §7, fact: "Lost edge: lift the brush off. Found line: start with pressure.", rules: [equal-values-lose-the-edge, sharp-at-centre, found-where-values-differ, plain-background-long-soft-strokes]}
  - {id: variety-overlap, section: §7, fact: "Match the stroke to the shape, complement it with an opposite one; overlap; never finish edges completely.", rules: [dabs-of-light, short-strokes-at-centre]}
  # §8 Background
  - {id: background-first, section: §8, fact: "Paint the background first or with the figure; it recedes.", rules: [background-recedes, far-background-merges]}
  - {id: background-kinds, section: §8, fact: "Four kinds of background: plain, imaginary, representational, abstract.", not_encoded: "Only the representational kind (painted from the photo) exists; the others need a background generator (open)."}
  - {id: inverted-background, section: §8, fact: "A plain background takes a colour from the portrait; the inverted background is common.", not_encoded: "Needs a plain-background generator (open)."}
  - {id: background-softer, section: §8, fact: "Same kind of strokes as the figure, softer edges; busy backgrounds confuse.", rules: [background-edges-soften, plain-background-no-detail, choppy-busy-background, plain-background-long-soft-strokes, busy-background-simplified]}
  - {id: background-temperature, section: §8, fact: "Warm backgrounds bring out warm flesh, cool ones cool tones; a light ground shows a dark figure.", not_encoded: "An image-wide choice, not a per-pixel rule: the value plan does not darken a light ground into a dark dominant (value_plan.ground_dark_reach, engine/painted.py; tested), so it shows a dark figure; the ground's temperature against the flesh is not modelled yet."}
