# Lost and found edges, steered by the centre of interest (KNOWLEDGE.md §4, §6).
variables:
  value:
    kind: input
    range: [0, 1]
    doc: Painted value (lightness) of the region, 0 black .. 1 white.
    terms:
      dark:  {trapmf: [0, 0, 0.25, 0.45]}
      mid:   {trimf: [0.25, 0.5, 0.75]}
      light: {trapmf: [0.55, 0.75, 1, 1]}
  coi_distance:
    kind: input
    range: [0, 1]
    doc: Distance to the centre of interest, 0 at it .. 1 at the farthest corner.
    terms:
      near: {zmf: [0.1, 0.4]}
      far:  {smf: [0.3, 0.7]}
  edge_hardness:
    kind: output
    range: [0, 1]
    resolution: 101
    defuzzify: sampled_centroid
    default: 0.5
    doc: How sharply a stroke meets its neighbour, 0 lost .. 1 hard.
    terms:
      lost:  {trimf: [0, 0, 0.3]}
      soft:  {trimf: [0.1, 0.35, 0.6]}
      found: {trimf: [0.4, 0.65, 0.9]}
      hard:  {trimf: [0.7, 1, 1]}
blocks:
  - name: edges
    operators: {and: min, or: max, implication: min, aggregation: max}
    rules:
      - id: sharp-at-centre
        if: coi_distance is near and value is not mid
        then: edge_hardness is hard
        source: KNOWLEDGE.md §6
        why: The sharpest edges belong at the centre of interest.
      - id: soft-away-from-centre
        if: coi_distance is far
        then: edge_hardness is soft
        weight: 0.8
        source: KNOWLEDGE.md §6
        why: Away from the centre of interest, edges soften.
