# Brush strokes: length, breaking the direction, choppy clothing and background (docs/painter-knowledge.md §7, §8).
blocks:
  - name: strokes
    doc: The character of the strokes.
    rules:
      - id: long-strokes-along-clear-forms
        if: coherence is aligned and not coi_distance is near
        then: stroke_length is long
        source: docs/painter-knowledge.md §7
        why: Where the form has one clear direction the stroke follows it in one pull.
      - id: short-strokes-at-centre
        if: coi_distance is near and contrast is high
        then: stroke_length is short
        source: docs/painter-knowledge.md §7
        why: Small forms at the centre of interest are modelled with short, placed strokes.
      - id: medium-strokes-on-skin
        if: skin is present
        then: stroke_length is medium
        weight: 0.7
        source: docs/painter-knowledge.md §7
        why: The face is painted with a painterly, moderate stroke that follows its planes.
      - id: choppy-clothes
        if: object is clothes
        then: stroke_length is short and opposing_strokes is many
        weight: strokes.opposing
        source: docs/painter-knowledge.md §7
        why: Clothing may be choppy and aggressive, in contrast with a painterly face.
      - id: choppy-busy-background
        if: background is present and busyness is busy
        then: stroke_length is short and opposing_strokes is some
        weight: strokes.opposing
        source: docs/painter-knowledge.md §7
        why: A busy background is broken into choppy strokes rather than copied.
      - id: break-monotony-on-skin
        if: skin is present and coherence is aligned
        then: opposing_strokes is some
        weight: strokes.opposing
        source: docs/painter-knowledge.md §7
        why: Strokes all in one direction are monotonous; a few laid against them give energy.
      - id: scattered-structure-few-opposing
        if: coherence is scattered and not object is clothes
        then: opposing_strokes is few
        source: docs/painter-knowledge.md §7
        why: Where the structure has no direction there is nothing to oppose.
      - id: plain-background-long-soft-strokes
        if: background is present and busyness is plain
        then: stroke_length is long and start_pressure is light and lift_off is lifts
        source: docs/painter-knowledge.md §8
        why: A plain background is laid in broad, soft strokes that recede behind the figure.
      - id: dabs-of-light
        if: tone_light is high and not coi_distance is near
        then: stroke_length is short and opposing_strokes is some
        weight: strokes.dabbing
        source: docs/painter-knowledge.md §7
        why: Light can be laid in short overlapping dabs rather than blended, for variety against longer strokes.
