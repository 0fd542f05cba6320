style:
  name: low-key
  description: Rembrandt-like chiaroscuro; deep darks, a small lit centre, the rest sinking into shadow.
set:
  value_plan.shadow_darkening: 0.55
  value_plan.key_bias: -1
  drama: 0.5
  coi.reach: 0.25
blocks:
  - name: tone
    rules:
      - id: low-key-darkens-away-from-the-light
        if: not coi_distance is near and not tone_highlight is high
        then: value_scale is darker
        weight: 0.8
        source: docs/painter-knowledge.md §1
        why: A low-key painting uses the dark end of the value scale; only the centre of interest keeps its light.
