# Tone comes first: masses, the value plan, and corrections of the photograph (docs/painter-knowledge.md §1, §5).
blocks:
  - name: tone
    doc: Values of the masses, and where the camera's values are not the painter's.
    rules:
      - id: shadow-side-darker
        if: tone_shadow is high and skin is present and shadow_contrast is flat
        then: value_scale is darker
        source: docs/painter-knowledge.md §1
        why: The side of the face turned away from the light is painted clearly darker than the lit side, about forty percent; where the photo's shadow side is already that much darker, it stays as it is.
      - id: planes-turned-from-the-light-darker
        if: n_dot_l is turned_away and skin is present and not tone_light is high and shadow_contrast is flat
        then: value_scale is darker
        weight: planes.shading
        source: docs/painter-knowledge.md §1
        why: A plane of the face turned away from the light belongs to the shadow side, even where the photo lifts it.
      - id: down-planes-borrow-colour
        if: down_facing is high and tone_shadow is high
        then: borrowed_colour is borrowed
        source: docs/painter-knowledge.md §3
        why: Shadow on planes turning down (under the chin, under the nose) picks up the colour of the clothing or background below.
      - id: other-shadows-keep-their-colour
        if: down_facing is low
        then: borrowed_colour is own
        source: docs/painter-knowledge.md §3
        why: Only planes turning down catch the colour reflected from below.
      - id: light-keeps-its-value
        if: tone_light is high
        then: value_scale is same
        source: docs/painter-knowledge.md §1
        why: The body tone carries the light's value; the masses keep their own ranges and do not borrow.
      - id: halftone-keeps-its-value
        if: tone_halftone is high
        then: value_scale is same
        source: docs/painter-knowledge.md §1
        why: The halftone sits between light and shadow; its value stays between them.
      - id: reflected-light-stays-dark
        if: tone_reflected_light is high and tone_shadow is high
        then: value_scale is same
        weight: 0.7
        source: docs/painter-knowledge.md §3
        why: Reflected light lifts a shadow only slightly; kept at the shadow's value it is not overdone.
      - id: lift-crushed-darks-near-centre
        if: value is dark and coi_distance is near and skin is present
        then: value_scale is lighter
        weight: 0.4
        source: docs/painter-knowledge.md §5
        why: The camera crushes the darks; near the centre of interest the painter finds more in them.
      - id: far-values-recede
        if: coi_distance is far and value is light and background is present
        then: value_scale is darker
        weight: 0.3
        source: docs/painter-knowledge.md §6
        why: Away from the centre of interest brightness is reduced so that the eye is not pulled away.
  - name: core
    doc: The core, the soft band where the form turns from the halftone into the shadow.
    rules:
      - id: core-where-halftone-meets-shadow
        if: tone_core is high and not background is present
        then: core_emphasis is strong
        weight: core.emphasis
        source: docs/painter-knowledge.md §3
        why: Where light meets shadow the form turns; its colour and value are truest there, neither washed by light nor hidden by shadow.
      - id: no-core-in-the-light
        if: (tone_light is high and tone_core is low) or background is present
        then: core_emphasis is none
        source: docs/painter-knowledge.md §3
        why: The light and the background have no core; only a turning form does.
