# What the rules conclude for the renderer (the contract: docs/annotations.md).
variables:
  value_scale:
    kind: output
    range: [0.4, 1.4]
    resolution: 51
    defuzzify: sampled_centroid
    default: 1
    doc: Factor on the region's class value; below 1 paints it darker.
    terms:
      darker:  {trimf: [0.4, "1 - value_plan.shadow_darkening", 1]}
      same:    {trimf: [0.85, 1, 1.15]}
      lighter: {trimf: [1, 1.2, 1.4]}
  temperature:
    kind: output
    range: [-1, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0
    doc: Colour temperature to paint with, -1 cool .. +1 warm.
    terms:
      cool:    {trapmf: [-1, -1, -0.6, -0.1]}
      neutral: {trimf: [-0.4, 0, 0.4]}
      warm:    {trapmf: [0.1, 0.6, 1, 1]}
  chroma_scale:
    kind: output
    range: [0, 1.5]
    resolution: 51
    defuzzify: sampled_centroid
    default: 1
    doc: Factor on the palette colour's chroma; below 1 greys it with its complement.
    terms:
      greyed:  {trimf: [0, 0.35, 0.75]}
      natural: {trimf: [0.65, 1, 1.2]}
      intense: {trimf: [1.1, 1.5, 1.5]}
  edge_hardness:
    kind: output
    range: [0, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0.5
    doc: How sharply a stroke meets its neighbour, 0 lost .. 1 hard.
    terms:
      lost:  {trimf: [0, 0, 0.3]}
      soft:  {trimf: [0.1, 0.35, 0.6]}
      found: {trimf: [0.4, 0.65, 0.9]}
      hard:  {trimf: [0.7, 1, 1]}
  detail:
    kind: output
    range: [0, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0.5
    doc: Level of detail, 0 only the largest brushes .. 1 down to the finest.
    terms:
      coarse: {trimf: [0, 0, 0.45]}
      medium: {trimf: [0.2, 0.5, 0.8]}
      fine:   {trimf: [0.55, 1, 1]}
  stroke_length:
    kind: output
    range: [0, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0.5
    doc: Stroke length relative to the brush, 0 dabs .. 1 long sweeps.
    terms:
      short:  {trimf: [0, 0, 0.45]}
      medium: {trimf: [0.2, 0.5, 0.8]}
      long:   {trimf: [0.55, 1, 1]}
  opposing_strokes:
    kind: output
    range: [0, 0.5]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0.1
    doc: Share of strokes laid in roughly the opposite direction.
    terms:
      few:  {trimf: [0, 0, 0.15]}
      some: {trimf: [0.05, 0.2, 0.35]}
      many: {trimf: [0.25, 0.5, 0.5]}
  start_pressure:
    kind: output
    range: [0, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0.5
    doc: Brush pressure where a stroke starts here, 0 light .. 1 pressed (a found line starts with pressure).
    terms:
      light:   {trimf: [0, 0, 0.6]}
      pressed: {trimf: [0.4, 1, 1]}
  lift_off:
    kind: output
    range: [0, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0.3
    doc: How far a stroke ending here lifts off the canvas, 0 stays down .. 1 fades and thins out (a lost edge).
    terms:
      stays: {trimf: [0, 0, 0.6]}
      lifts: {trimf: [0.4, 1, 1]}
  core_emphasis:
    kind: output
    range: [0, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0
    doc: How strongly the core (the band where the form turns from halftone into shadow) is stressed with its truest, strongest colour.
    terms:
      none:   {trimf: [0, 0, 0.2]}
      strong: {trimf: [0.5, 1, 1]}
  background_treatment:
    kind: output
    range: [0, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0
    doc: How far the background is subdued, 0 painted as seen .. 1 merged into its own broad, greyed colour so that it recedes.
    terms:
      as_seen:  {trimf: [0, 0, 0.5]}
      subdued:  {trimf: [0.3, 1, 1]}
  borrowed_colour:
    kind: output
    range: [0, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0
    doc: How far a shadow takes the colour of the clothing (or the background) below it, 0 its own .. 1 fully.
    terms:
      own:      {trimf: [0, 0, 0.3]}
      borrowed: {trimf: [0.3, 1, 1]}
  highlight:
    kind: output
    range: [0, 1]
    resolution: 51
    defuzzify: sampled_centroid
    default: 0
    doc: Whether a last, sparse highlight stroke belongs here.
    terms:
      none: {trimf: [0, 0, 0.5]}
      spot: {trimf: [0.5, 1, 1]}
