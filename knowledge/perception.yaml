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
    doc: Strength of the value-clumping correction, values the camera piled up spread out again, around the sitter's complexion (perception.complexion_kept); 0 off (§5). `--clumping` sets it.
  perception.complexion_kept:
    default: 1
    range: [0, 1]
    unit: share
    doc: How much of the clumping correction's move of the skin's median value is taken back, from the whole picture, so that the correction stretches the values around the complexion rather than moving it (§5, and respect for the sitter). At 0 every value moves towards its rank among the figure's values, which lightens a dark complexion among darker hair and clothing and darkens a fair one among lighter whites. The skin painted against the photo (L* seen at 6 px, mean), 1 against 0, is profile +1.2 against +7.8, warm-key +0.4 against +2.4, studio +1.3 against -3.1, high-key +2.6 against -4.7, and the median distance 2.9 against 8.4, 2.8 against 3.7, 2.4 against 3.2, 4.5 against 4.8.
  perception.skin_lights_kept:
    default: 1
    range: [0, 1]
    unit: share
    doc: How much of the clumping correction's lift of the sitter's lighter skin (above the skin's median value) above the photo's own value is taken back. The camera piles the lights up towards white, and the painter darkens what reads too light (§5); the correction's stretch around the complexion (perception.complexion_kept) would otherwise lift the lit skin further, to near white on a fair sitter. The lit skin painted against the photo (L* seen at 3 px, median; share more than 8 L* lighter), 1 against 0, is high-key -2.0 against +3.8 (0.2% against 11.7%; its lightest tenth 87.0 against 95.9, the photo's 90.1), smiling +0.8 against +3.6 (1.8% against 9.5%), frontal-flat 0.0 against +2.1 (5.3% against 9.8%), studio -1.4 against +2.6 (0.5% against 3.5%), warm-key -0.6 against +1.9 (2.1% against 7.2%). The cost is in likeness; the face mesh's feature landmarks on the painting, median of seeds 0-4 as % of the inter-ocular distance, are smiling 2.49 against 2.03, warm-key 2.42 against 1.97, frontal-flat 2.60 against 2.27, glasses 1.59 against 1.70, high-key 2.19 against 2.19 (mean of eight shared photos 2.52 against 2.37).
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
