style:
  name: impressionistic
  description: Broken colour in short dabs, pushed chroma in the light, soft detail everywhere.
set:
  finish: -0.4
  strokes.dabbing: 0.9
  brush.pickup: 0.3  # broken colour: dabs laid side by side, not blended into each other
  strokes.opposing: 0.8
  colour.intensity: 0.7
  colour.shadow_greying: 0.6
