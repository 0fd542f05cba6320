# The centre of interest: detail where the eye should rest (docs/painter-knowledge.md §3, §5, §6, §8).
blocks:
  - name: detail
    doc: How fine the brushes go, region by region.
    rules:
      - id: detail-at-centre
        if: coi_distance is near and not background is present and not tone_shadow is high and not object is skin
        then: detail is fine
        source: docs/painter-knowledge.md §6
        why: Detail is spent where the eye should rest, at the centre of interest; the skin's planes there stay simplified (skin-planes-simplified).
      - id: features-drawn-at-centre
        if: coi_distance is near and (object is skin or object is eyes) and edge_value_difference is different
        then: detail is fine
        source: docs/painter-knowledge.md §6
        why: Near the centre of interest the features are drawn with the brush where the values change sharply, the lid lines, the nostrils, the line between the lips, in the shadow too (an eye in its socket's shadow is still drawn).
      - id: skin-planes-simplified
        if: coi_distance is near and object is skin and not tone_shadow is high
        then: detail is medium
        source: docs/painter-knowledge.md §1, §6
        why: Even at the centre of interest the planes of the face are laid in with few strokes; the features, not the pores, carry the detail.
      - id: eyes-and-lips-get-detail
        if: (object is eyes or object is lips) and not coi_distance is far
        then: detail is fine
        source: docs/painter-knowledge.md §6
        why: A gaze or a smirk carries the sitter's personality; it is drawn with the smallest brushes.
      - id: less-detail-far-away
        if: coi_distance is far
        then: detail is coarse
        source: docs/painter-knowledge.md §6
        why: Away from the centre of interest detail is reduced.
      - id: no-detail-in-shadow
        if: tone_shadow is high and not (coi_distance is near and edge_value_difference is different)
        then: detail is coarse
        source: docs/painter-knowledge.md §3
        why: Shadows carry no texture and no detail.
      - id: middle-detail-in-the-light
        if: tone_light is high and not coi_distance is far
        then: detail is medium
        weight: 0.8
        source: docs/painter-knowledge.md §3
        why: Detail is found in the light rather than the shadow.
      - id: plain-background-no-detail
        if: background is present
        then: detail is coarse
        source: docs/painter-knowledge.md §8
        why: The background recedes; it is painted in larger, simpler strokes.
