style:
  name: alla-prima
  description: A quick direct sketch; large long strokes, little detail beyond the centre of interest.
set:
  finish: -0.8
  strokes.dabbing: 0
  brush.pickup: 1  # wet into wet: painted in one sitting, each stroke drags the wet paint beneath along
blocks:
  - name: strokes
    rules:
      - id: sketch-in-long-strokes
        if: not coi_distance is near
        then: stroke_length is long
        source: docs/painter-knowledge.md §7
        why: Painted in one sitting, the masses are laid in with long, direct strokes and left alone.
  - name: detail
    rules:
      - id: sketch-leaves-detail-out
        if: not coi_distance is near
        then: detail is coarse
        source: docs/painter-knowledge.md §6
        why: A sketch finishes only the centre of interest.
