# How perception sees the photo the way a painter does (docs/painter-knowledge.md §1, §2, §5, §6).
# Perception reads these before any rule runs; `--set perception.NAME=V` or a style moves them.
parameters:
  perception.mass_size:
    default: 0.03
    range: [0.002, 0.2]
    unit: fraction of the long side
    doc: The squint, the size of the smallest mass; smaller islands merge into their surroundings (§1). `--mass-size` sets it.
  perception.fine_size:
    default: 0.008
    range: [0.002, 0.05]
    unit: fraction of the long side
    doc: The scale at which the nine fine values are seen inside the masses (§1); the brush's finer levels squint no finer than this.
  perception.clumping:
    default: 0.3
    range: [0, 1]
    unit: share
    doc: Strength of the value-clumping correction, values the camera piled up in its darks and lights spread out again towards the middle (perception.crushed_below, perception.crushed_above); 0 off (§5). `--clumping` sets it.
  perception.detail_in_lights:
    default: 0
    range: [0, 1]
    unit: switch (below 0.5 the darks, from 0.5 the lights)
    doc: Recover the detail the camera lost in the lights instead of the darks, never both (§5). `--detail-side` sets it.
  perception.detail_scale:
    default: 0.01
    range: [0.002, 0.05]
    unit: fraction of the long side
    doc: Size of the local detail the clumping correction recovers (value minus its surroundings at this scale).
  perception.detail_darks_below:
    default: 0.3
    range: [0.05, 0.5]
    unit: value (0..1)
    doc: Detail is recovered fully below this value when recovering the darks, fading out by the middle value 0.5.
  perception.detail_lights_above:
    default: 0.7
    range: [0.5, 0.95]
    unit: value (0..1)
    doc: Detail is recovered fully above this value when recovering the lights, fading in from the middle value 0.5.
  perception.crushed_below:
    default: 0.3
    range: [0.05, 0.5]
    unit: value (0..1)
    doc: The darks the camera crushed. The clumping correction lifts a value towards its rank among the figure's values fully below this, less and less up to the middle value 0.5, and never darkens a value below 0.5 (§5, lighten what reads too dark). A middle value keeps its place, so a dark complexion among darker hair and clothing is not lightened (the warm-key sitter's skin (black hair and dress) is painted 0.2 L* darker than the photo on average, seen at 6 px, the busy-background sitter's 3.9 L* lighter). 0.5 lifts every dark value by its rank.
  perception.crushed_above:
    default: 0.7
    range: [0.5, 0.95]
    unit: value (0..1)
    doc: The lights the camera crushed. The clumping correction lowers a value towards its rank among the figure's values fully above this, less and less down to the middle value 0.5, and never lightens a value above 0.5 (§5, darken what reads too light). A middle value keeps its place, so a fair complexion among lighter whites is not darkened (the studio sitter's skin is painted 1.8 L* darker than the photo on average, seen at 6 px). 0.5 lowers every light value by its rank.
  perception.key_high:
    default: 0.62
    range: [0.5, 0.9]
    unit: value (0..1)
    doc: A figure whose median squinted value lies above this is in a high key (§1).
  perception.key_low:
    default: 0.38
    range: [0.1, 0.5]
    unit: value (0..1)
    doc: A figure whose median squinted value lies below this is in a low key (§1).
  perception.tone_transition:
    default: 0.04
    range: [0.005, 0.15]
    unit: value (0..1)
    doc: Half-width of the soft passage between two masses' tone types around each mass threshold.
  perception.hard_edge_radius:
    default: 0.006
    range: [0.001, 0.03]
    unit: fraction of the long side
    doc: Light and shadow this close together across a steep step make a hard edge, whose shadow is a cast shadow (§3).
  perception.reflected_lift:
    default: 0.08
    range: [0.02, 0.3]
    unit: value (0..1)
    doc: Shadow this much lighter than the shadow around it is fully reflected light (§1, §3).
  perception.highlight_size:
    default: 0.004
    range: [0.001, 0.02]
    unit: fraction of the long side
    doc: Largest radius of a highlight spot (§2, highlights are small).
  perception.highlight_contrast:
    default: 0.04
    range: [0.01, 0.2]
    unit: value (0..1)
    doc: A spot must stand this much above its surroundings to begin to be a highlight (fully at three times this).
  perception.highlight_value:
    default: 0.8
    range: [0.6, 0.95]
    unit: value (0..1)
    doc: Highlights are near-white; a spot is half a highlight at this value (fully at 0.08 above, not at 0.08 below).
  perception.highlight_chroma:
    default: 0.3
    range: [0.05, 1]
    unit: CIE C*/100
    doc: A spot of this chroma or more is coloured, not a highlight.
  perception.core_width:
    default: 0.02
    range: [0.002, 0.1]
    unit: fraction of the long side
    doc: How far the core reaches into the halftone from the shadow mass (§3).
  perception.warm_light_margin:
    default: 0.02
    range: [0, 0.3]
    unit: temperature (-1..1)
    doc: The light is warm (or cool) when the lit skin is this much warmer (or cooler) than the shadowed skin (§2).
  perception.warm_light_above:
    default: 0.15
    range: [0, 1]
    unit: temperature (-1..1)
    doc: Lit skin warmer than this makes the light warm whatever the shadows do (skin under daylight reads warm, §2).
  perception.chroma_saturation:
    default: 30
    range: [5, 100]
    unit: CIELAB C*
    doc: A colour this saturated has its hue's full temperature; greyer colours are proportionally more neutral (§2).
  perception.palette_colours:
    default: 5
    range: [1, 12]
    unit: colours
    doc: Colours in the plan's overall palette, chosen before painting (§2).
  perception.mass_palette_colours:
    default: 4
    range: [1, 12]
    unit: colours
    doc: Colours in each mass's palette (shadow, halftone, light).
  perception.edge_contrast_norm:
    default: 0.2
    range: [0.05, 0.5]
    unit: value (0..1)
    doc: A figure whose squinted values spread this much (standard deviation) gets an edge gain of 1; flatter photos get lower gain, down to 0.5.
  perception.importance_falloff:
    default: 0.25
    range: [0.05, 1]
    unit: share of the image's farthest distance
    doc: Importance falls to 1/e this far from the centre of interest (§6).
