# The centre of interest: detail where the eye should rest (docs/painter-knowledge.md §3, §5, §6, §8).
blocks:
  - name: detail
    doc: How fine the brushes go, region by region.
    rules:
      - id: detail-at-centre
        if: coi_distance is near and not background is present
        then: detail is fine
        source: docs/painter-knowledge.md §6
        why: The painter creates the centre of interest; detail belongs there.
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
        if: tone_shadow is high and not coi_distance is near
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
