style:
  name: expressionistic
  description: Intense colour, strong light-shadow drama and energetic opposing strokes.
set:
  drama: 1
  colour.intensity: 1
  strokes.opposing: 1
  colour.shadow_greying: 0.4
blocks:
  - name: chroma
    rules:
      - id: expressive-colour-everywhere
        if: not chroma is grey
        then: chroma_scale is intense
        weight: 0.8
        source: docs/painter-knowledge.md §2
        why: Expressionism overrides the photograph's colour; the palette is pushed towards full intensity.
