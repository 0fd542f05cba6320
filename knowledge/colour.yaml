# Colour follows tone; temperature first; greying with the complement (docs/painter-knowledge.md §2, §3).
blocks:
  - name: temperature
    doc: Light gives its temperature; shadow takes the opposite.
    rules:
      - id: warm-light-warms-the-lights
        if: light_warmth is warm and tone_light is high
        then: temperature is warm
        source: docs/painter-knowledge.md §2
        why: A warm light gives its warmth to what it touches.
      - id: warm-light-cools-the-shadows
        if: light_warmth is warm and tone_shadow is high
        then: temperature is cool
        source: docs/painter-knowledge.md §2
        why: Under a warm light the shadows take the opposite, cool temperature.
      - id: cool-light-cools-the-lights
        if: light_warmth is cool and tone_light is high
        then: temperature is cool
        source: docs/painter-knowledge.md §2
        why: A cool light cools what it touches.
      - id: cool-light-warms-the-shadows
        if: light_warmth is cool and tone_shadow is high
        then: temperature is warm
        source: docs/painter-knowledge.md §2
        why: Under a cool light the shadows turn warm.
      - id: neutral-light-neutral-colour
        if: light_warmth is neutral
        then: temperature is neutral
        source: docs/painter-knowledge.md §2
        why: Without a temperature in the light there is none to pass on or to oppose.
      - id: halftone-between
        if: tone_halftone is high and not light_warmth is neutral
        then: temperature is neutral
        weight: 0.6
        source: docs/painter-knowledge.md §2
        why: Where light turns to shadow the temperature passes through neutral; warm and cool stay unequal.
      - id: highlight-opposes-the-light
        if: tone_highlight is high and light_warmth is warm and skin is present
        then: temperature is cool and highlight is spot
        source: docs/painter-knowledge.md §2
        why: Highlights mirror the light source on the sitter's skin, eyes and lips and take the temperature opposite to a warm light; white hair, a white collar, a stripe are local colour, painted in their mass.
      - id: highlight-opposes-a-cool-light
        if: tone_highlight is high and light_warmth is cool and skin is present
        then: temperature is warm and highlight is spot
        source: docs/painter-knowledge.md §2
        why: Under a cool light the highlight turns warm.
      - id: no-highlight-elsewhere
        if: tone_highlight is low or skin is absent
        then: highlight is none
        source: docs/painter-knowledge.md §2
        why: Highlights appear only where they really are, and sparingly.
  - name: chroma
    doc: Strong colour in the light and the core, greyed in the shadows and far away.
    rules:
      - id: grey-the-shadows
        if: tone_shadow is high and not chroma_to_light is quieter
        then: chroma_scale is greyed
        weight: colour.shadow_greying
        source: docs/painter-knowledge.md §3
        why: No strong colour in the shadows; they are darkened with the complement, not with black.
      - id: quiet-shadow-colour-kept
        if: tone_shadow is high and value is deep and not chroma is vivid
        then: chroma_scale is natural
        weight: colour.shadow_colour_kept
        source: docs/painter-knowledge.md §5
        why: In the deepest shadow a quiet colour (the brown of dark skin, of hair, in shadow) is greyed already; greyed again it turns to black, so it keeps part of its colour against grey-the-shadows and the shadow reads as flesh, hair or cloth rather than one dark grey - more subtle colour in the darks than the photo shows.
      - id: quiet-shadows-keep-their-colour
        if: tone_shadow is high and chroma_to_light is quieter
        then: chroma_scale is natural
        source: docs/painter-knowledge.md §3
        why: What the shadows must not have is strong colour, stronger than the flesh in the light; a shadow already quieter than the light is greyed no further (the temperature shift still cools it), or flesh in shadow turns to the grey of the ground behind the head and the face loses its shadow side.
      - id: features-keep-their-colour
        if: (object is eyes or object is lips) and not coi_distance is far
        then: chroma_scale is natural
        weight: colour.feature_colour_kept
        source: docs/painter-knowledge.md §6
        why: The lips and the eyes of a face looked at keep their own colour in their darks (the line between the lips, the corners of the mouth, the lids' shadow) against grey-the-shadows, which is for the shadow masses; greyed like a mass the mouth turns to a dead grey line. Intense colour is left out away from the centre, not at it.
      - id: strongest-colour-in-the-core
        if: tone_halftone is high and skin is present and form_turn is gradual
        then: chroma_scale is intense
        source: docs/painter-knowledge.md §3
        why: The core, where the form turns, shows the truest colour; painters put their strongest colour there.
      - id: natural-colour-in-the-light
        if: tone_light is high
        then: chroma_scale is natural
        source: docs/painter-knowledge.md §2
        why: In the light the colour follows its value without being pushed.
      - id: vivid-colour-pushed
        if: chroma is vivid and not tone_shadow is high and not coi_distance is far
        then: chroma_scale is intense
        weight: colour.intensity
        source: docs/painter-knowledge.md §2
        why: Complements side by side intensify each other; a painter may push a vivid colour further in the light.
      - id: quiet-colour-far-away
        if: coi_distance is far and chroma is vivid
        then: chroma_scale is greyed
        weight: 0.7
        source: docs/painter-knowledge.md §6
        why: Intense colour away from the centre of interest would pull the eye away from it.
  - name: harmony
    doc: The palette's harmony around the dominant colour (docs/painter-knowledge.md §2), on a Munsell-like wheel.
    rules:
      - id: analogous-colours-kept
        if: hue_offset is analogous and chroma is vivid and not tone_shadow is high
        then: chroma_scale is natural
        weight: 0.6
        source: docs/painter-knowledge.md §2
        why: Hues next to the dominant one form an analogous harmony; they keep their colour and the dominant stays evident.
      - id: complement-greyed-away-from-centre
        if: hue_offset is complementary and chroma is vivid and not coi_distance is near
        then: chroma_scale is greyed
        weight: colour.complement_greying
        source: docs/painter-knowledge.md §2
        why: The dominant's complement at full intensity belongs only in a small area; greyed, more of it can be used.
      - id: complement-accent-at-centre
        if: hue_offset is complementary and chroma is vivid and coi_distance is near
        then: chroma_scale is intense
        weight: 0.7
        source: docs/painter-knowledge.md §2
        why: A small area of the full complement next to the dominant intensifies both; the centre of interest is where it belongs.
      - id: discords-sparingly
        if: hue_offset is discordant and chroma is vivid and coi_distance is far
        then: chroma_scale is greyed
        weight: 0.5
        source: docs/painter-knowledge.md §2
        why: Discords, equidistant from the dominant, are used sparingly; far from the centre they are quietened.
