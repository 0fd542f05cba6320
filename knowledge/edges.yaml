# Lost and found edges, steered by the centre of interest (docs/painter-knowledge.md §3, §4, §6).
blocks:
  - name: edges
    doc: Where strokes meet sharply and where they melt.
    rules:
      - id: sharp-at-centre
        if: coi_distance is near and edge_value_difference is different
        then: edge_hardness is hard and start_pressure is pressed and lift_off is stays
        source: docs/painter-knowledge.md §6
        why: The sharpest edges belong at the centre of interest, best with a strong value shift.
      - id: equal-values-lose-the-edge
        if: edge_value_difference is equal
        then: edge_hardness is lost and lift_off is lifts
        source: docs/painter-knowledge.md §4
        why: An edge is lost where the two shapes have the same value; the brush lifts off there.
      - id: found-where-values-differ
        if: edge_value_difference is different and not coi_distance is near and not background is present
        then: edge_hardness is found and start_pressure is pressed
        weight: 0.7
        source: docs/painter-knowledge.md §4
        why: Where the values differ the edge is found again, less sharply away from the centre.
      - id: soft-away-from-centre
        if: coi_distance is far
        then: edge_hardness is soft and start_pressure is light
        weight: 0.8
        source: docs/painter-knowledge.md §6
        why: Away from the centre of interest edges soften, so the eye glides over them.
      - id: soft-shadow-edges
        if: tone_shadow is high and form_turn is gradual
        then: edge_hardness is soft
        source: docs/painter-knowledge.md §3
        why: Form shadows have soft edges, the softer the more gradually the form turns.
      - id: sharper-where-the-form-turns-abruptly
        if: form_turn is abrupt and tone_halftone is high
        then: edge_hardness is found
        source: docs/painter-knowledge.md §3
        why: A form that turns sharply (the nose) has a sharper shadow edge than one that turns gently (the cheek).
      - id: sharp-turns-of-the-planes-found
        if: plane_turn is sharp and skin is present and not coi_distance is far
        then: edge_hardness is found
        weight: 0.6
        source: docs/painter-knowledge.md §4
        why: The edge plan tells the form's story - where the planes turn sharply (the sides of the nose) the edge is found; across the gentle cheek it stays soft.
      - id: cast-shadows-are-hard
        if: tone_cast_shadow is high
        then: edge_hardness is hard
        source: docs/painter-knowledge.md §3
        why: Cast shadows have hard edges nearest the form that casts them.
      - id: background-edges-soften
        if: background is present
        then: edge_hardness is soft
        source: docs/painter-knowledge.md §8
        why: The background is painted with the same strokes but softer edges, so that it recedes.
