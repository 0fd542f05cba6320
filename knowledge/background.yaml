# The background recedes behind the figure (docs/painter-knowledge.md §6, §8).
blocks:
  - name: background
    doc: How far the background is subdued.
    rules:
      - id: background-recedes
        if: background is present
        then: background_treatment is subdued
        weight: background.recession
        source: docs/painter-knowledge.md §8
        why: The background is painted first or with the figure, and it recedes behind it.
      - id: busy-background-simplified
        if: background is present and busyness is busy
        then: background_treatment is subdued
        source: docs/painter-knowledge.md §8
        why: A busy background confuses unless it is simplified; its many colours are merged into a few broad ones.
      - id: far-background-merges
        if: background is present and coi_distance is far
        then: background_treatment is subdued
        weight: 0.9
        source: docs/painter-knowledge.md §6
        why: Away from the centre of interest contrast and intense colour are reduced so that the eye stays on the sitter.
      - id: figure-painted-as-seen
        if: not background is present
        then: background_treatment is as_seen
        source: docs/painter-knowledge.md §8
        why: Only the background recedes; the figure keeps its own colours and contrasts.
