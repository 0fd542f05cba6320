style:
  name: realist
  description: Academic realism; finished detail at the centre of interest, calm strokes, greyed shadows.
set:
  finish: 0.6
  strokes.opposing: 0.3
  strokes.dabbing: 0.05
  colour.intensity: 0.15
