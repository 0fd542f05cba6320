# Low-level parameters (the axes of the style space) and higher-level constructs made only of them.
parameters:
  value_plan.shadow_darkening:
    default: 0.4
    range: [0.1, 0.6]
    unit: share of the value
    doc: The shadow side is painted this much darker than it would be (docs/painter-knowledge.md §1, about 40%).
  value_plan.dominance:
    default: 0.8
    range: [0.67, 0.9]
    unit: share of the picture
    doc: Least share of the picture the dominant value (dark, middle or light) covers; the other two together then cover less than half of it (docs/painter-knowledge.md §1).
  value_plan.key_bias:
    default: 0
    range: [-1, 1]
    unit: -1 dark .. +1 light
    doc: Which value may dominate, -1 the dark (a low key) .. 0 the largest .. +1 the light (a high key).
  value_plan.contrast:
    default: 0
    range: [-0.6, 1]
    unit: share of the value range
    doc: The painted values spread this much farther from the middle value than the photo's (negative, closer), before they are massed; the light-shadow contrast a painter plays up or down (§1).
  value_plan.massing_reach:
    default: 0.45
    range: [0.05, 1]
    unit: value (0..1)
    doc: Massing moves a value into the dominant group only from this close to it; a value farther off keeps its group (a dark coat is not painted light to make the light dominate).
  value_plan.massing_coherence:
    default: 0.05
    range: [0, 0.3]
    unit: fraction of the long side
    doc: On the background and on the hair, whether massing may move a value into the dominant group is judged on that region's own values around it seen at this scale (a Gaussian's sigma), so that each is massed whole rather than with its lightest (or darkest) patches left behind as blobs (black hair's sheen goes into the dark with it); the rest of the figure's pixels are judged alone, its accents kept (§1, §8); 0 judges every pixel alone.
  value_plan.skin_reach:
    default: 0.1
    range: [0, 1]
    unit: value (0..1)
    doc: On the skin and around the centre of interest (importance above 0.5) massing moves a value only from this close to the dominant group; the face keeps its light and its modelling (respect for the sitter).
  value_plan.skin_shadow_reach:
    default: 0
    range: [0, 1]
    unit: value (0..1)
    doc: Where the dark group dominates, massing moves a value of the skin into it only from this close (and no farther than value_plan.skin_reach); light and shadow do not borrow values from each other (§1), so at 0 the face's light and halftones are not painted in its shadows' values and the head keeps its silhouette against a dark ground. At value_plan.skin_reach (0.1) the skin is massed into a dark dominant as into a light one, and the side-lit sitter's shadowed cheek and jaw then go into the dark ground (the mesh's landmarks 2.58% -> 2.75% of the inter-ocular distance, median of seeds 0-11).
  value_plan.neck_light_reach:
    default: 0
    range: [0, 1]
    unit: value (0..1)
    doc: Where the light group dominates, massing moves a value of the skin below the jaw (the chin's underside and the neck, below the plan's face record's jaw row) into it only from this close at the jaw (and no farther than value_plan.skin_reach); the neck in the shadow the jaw casts, lifted into the face's light, loses the jaw's contour that holds the head on the neck (§1 light and shadow do not borrow values, §3). At 0 the neck keeps its own value there; the smiling sitter's neck under her chin (photographed 0.46-0.50) is painted 0.42-0.50 instead of 0.61, her lit chin's value, and the face mesh finds the chin (the bottom quarter of the face's outline) 2.7/4.9/1.4% of the inter-ocular distance from the photo's rather than 4.8/6.8/3.7% (seeds 0-2).
  value_plan.neck_shadow_length:
    default: 0.3
    range: [0.05, 2]
    unit: face heights
    doc: How far down the neck the shadow under the jaw reaches for the massing (value_plan.neck_light_reach at the jaw, the skin's own reach this many face heights below it); the body below it is massed as the rest of the figure, so that keeping the jaw's shadow does not make the massing lift the face's own modelling instead.
  value_plan.ground_dark_reach:
    default: 0.25
    range: [0, 1]
    unit: value (0..1)
    doc: Where the dark group dominates, massing moves the background into it only from this close (judged on the background seen whole, value_plan.massing_coherence); a light ground shows the shape of a dark figure, while darkened it merges with the figure's dark tones, its hair and clothes lost in it (§8). At 1 the glasses sitter's light background (photo value 0.78) is painted dark (0.16) to make the dark dominate; at 0.25 it keeps its light, and the light dominates (value_plan.key_fallback). A middle-valued ground, near the darks, is still darkened (the studio sitter's).
  value_plan.key_fallback:
    default: 0.7
    range: [0, 0.9]
    unit: share of the picture
    doc: When the leading end of the scale (the light, or the dark) can cover less than this share of the picture within the reaches above (the sitter's skin, hair and clothes kept), and the other end can cover more, the other end dominates; a sitter in a black suit before a middle-valued background is painted in a low key rather than having his suit painted light (§1, unequal dominant value). 0 never changes the leader.
  value_plan.hair_reach:
    default: 0.2
    range: [0, 1]
    unit: value (0..1)
    doc: On the hair (perception's object map) massing moves a value only from this close to the dominant group, judged on the hair seen whole (value_plan.massing_coherence); black hair is not painted into a light background, nor white hair into a dark one, and the head keeps its silhouette (§1, §8). At 1, and value_plan.hair_light_reach 1 where the light dominates, the hair is massed like the rest of the figure (the frontal-flat sitter's black hair then painted a median 35.9 L* from the photo's, against 8.8 by default).
  value_plan.hair_dark_reach:
    default: 0.1
    range: [0, 1]
    unit: value (0..1)
    doc: Where the dark group dominates, massing moves the hair into it only from this close (judged on the hair seen whole, as value_plan.hair_reach is); grey, white or fair hair turned from the light keeps its halftone rather than being painted in the dark ground's value, and the head keeps its shape and the hair its colour against the ground (§1, §8). At 1 the studio sitter's white hair at the temple goes into the dark as a brown patch, 13.8% of his hair painted more than 15 L* darker than the photo; at 0.1 none of it.
  value_plan.hair_light_reach:
    default: 0
    range: [0, 1]
    unit: value (0..1)
    doc: Where the light group dominates, massing lifts the hair into it only from this close (judged on the hair seen whole, as value_plan.hair_reach is); a light ground shows the shape of the head, while the hair lifted into the ground's value merges with it (§8). At 0.2 (value_plan.hair_reach) the smiling sitter's blond hair (photo value 0.36-0.60 at its quartiles) is painted 0.64, the value of the ground beside it; at 0 it keeps 0.35-0.64, and the light covers 0.67 of her painting instead of 0.76.
  value_plan.feature_reach:
    default: 0.05
    range: [0, 1]
    unit: value (0..1)
    doc: On the features to be drawn (the percept feature, the eyes and lids, brows, nose and mouth) massing moves a value only from this close to the dominant group; the brow, the lid and the nose's shadow side keep their values and the face its likeness rather than being lifted into a dominant light or sunk into a dominant dark (§1, §6). Where the light dominates, at 1 (massed like the rest of the face) 13.5% of the busy-background sitter's features are painted more than 10 L* lighter than the photo, his lit brow ridge a golden patch over the brows; at 0.05 3.0%, at 0 1.0%. The face mesh finds the features of the paintings of the five light-dominant shared photos a mean 2.14% of the inter-ocular distance from the photo's at 1, 2.00% at 0.05 (median of seeds 0-2). At 0 the lifted halftones no longer set the features off, and the glasses sitter's detail at the centre of interest falls to 1.49-1.52 times the photo's ratio (1.52-1.59 at 0.05).
  value_plan.clothes_reach:
    default: 0.15
    range: [0, 1]
    unit: value (0..1)
    doc: On the clothes (perception's object map) massing moves a value only from this close to the dominant group; a dark coat or a white collar keeps its value and the figure its shape, rather than melting into a light (or dark) background to make one value dominate (§1). At 1 the clothes are massed like the rest of the figure, and the glasses sitter's black suit (photo L* 17) is painted at L* 66 to make the background's light dominate; at 0.15 it keeps its value. At 0.3 the smiling sitter's dark grey top (photo L* 44) is painted at L* 63, near her light ground, at 0.15 at 48; a white suit's shadowed folds, near the light, still go into it (the astronaut's light then covers 69% of the painting).
  value_plan.dark_range:
    default: 0.7
    range: [0, 1]
    unit: share of the dark steps' spread
    doc: The dark group, where the shadows lie, is painted in this share of its steps' spread (value_plan.steps), drawn together around value_plan.dark_centre; the shadows' narrower range of values (§3). The dark group also holds the darks that are not shadows, a black beard or hair, and on a dark-skinned sitter much of the face's modelling; drawn together too far they merge (at 0.4 the three dark steps lie 4 L* apart, and the frontal-flat sitter's black beard is painted in the same dark as the shadowed skin around it). At 0.7 with layers.step_cut_in, against 0.4 without, the face mesh finds the landmarks nearer the photo's on 7 of the 9 shared photos where it finds a face (median of seeds 0-3; frontal-flat 3.0 -> 2.2% of the inter-ocular distance, its face oval 6.1 -> 4.0%).
  value_plan.dark_centre:
    default: 0.5
    range: [0, 1]
    unit: share of the dark group's range
    doc: Where the dark group's steps are drawn together (value_plan.dark_range), from its foot (0, the darkest dark) to its top (1, where shadow meets halftone); 0.5, its middle. Higher lightens the face's shadows, which lie in the group's upper part, and lifts the background's darks with them (on the paintings at 0.65 against 0.5, the warm-key sitter's dark background is painted at L* 12.9 against 11.7). value_plan.key_dark_shift moves it with the photo's key.
  value_plan.key_dark_shift:
    default: 0.25
    range: [0, 0.5]
    unit: share of the dark group's range
    doc: For a high-key photo value_plan.dark_centre moves up the dark group by this, for a low-key one down by it (perception's key); high, middle and low key paintings use different parts of the scale, and a high key's darks are light ones too (§1). On the high-key sitter, 0.25 against 0 paints her skin in the dark group at median L* 40.4 against 37.6 (seed 0; 41.9 against 38.8 on seed 1), and 0.0% of her skin more than 15 L* darker than the photo against 0.10% (0.0% against 0.0%).
  value_plan.steps:
    default: 3
    range: [1, 5]
    unit: values per band
    doc: Each of the dark, middle and light bands is painted in this many values, the middle of each of its equal parts; three gives the usual nine (§1, about 9 values in all; not every painting uses all 9), two a broader six, one the three gross masses alone.
  value_plan.drawn_gradation:
    default: 1
    range: [0, 1]
    unit: share of the gradation within a step
    doc: On the features to be drawn (the percept feature, the eyes and lids, brows, nose and mouth) the painted value keeps this share of the photo's gradations within its step instead of snapping to one of the nine values, so the lid, the nostril and the line between the lips keep their modelling; the value stays in its mass (§1, finer gradations sit inside the masses and know which mass they belong to; §6). 0 snaps them like the rest.
  value_plan.turn:
    default: 1
    range: [0, 1]
    unit: share of the neighbours' move
    doc: On the skin away from the features to be drawn (which keep their values, value_plan.feature_reach), a value the dominant value's massing left where it was moves this share of the way its neighbours were moved (seen over value_plan.turn_width), staying in its own band; a halftone beside a light lifted into the dominant light is lifted with it, so the form still turns from the light through the halftone's steps, softly, rather than stepping from the lifted light to the halftone left behind (§1 finer gradations sit inside the masses; §3 the more gradually a form turns, the softer its edge). 0 leaves them where they were.
  value_plan.turn_width:
    default: 0.04
    range: [0.002, 0.1]
    unit: fraction of the long side
    doc: How far around a value the massing's moves are seen when its neighbours carry it with them (value_plan.turn); about the width of a soft turn on a forehead or a cheek.
  value_plan.kept_importance:
    default: 0.5
    range: [0, 1]
    unit: importance (0..1)
    doc: Around the centre of interest, where importance exceeds this, values move no farther than on the skin (value_plan.skin_reach); the painter keeps the modelling where the eye rests (§6).
  value_plan.key_follow:
    default: 1
    range: [0, 1]
    unit: share of the photo's key
    doc: How far the photo's own key (perception's low, middle or high) moves key_bias before the dominant value is chosen; at 1 a high-key photo's light group dominates when within key_reach of the largest, so a high-key portrait is not painted in a middle key (§1, high, middle and low key paintings use different parts of the scale).
  value_plan.key_reach:
    default: 0.25
    range: [0, 0.5]
    unit: share of the picture
    doc: At key_bias -1 (or +1) the dark (or light) dominates when its share is within this of the largest group's.
  value_plan.importance_cost:
    default: 3
    range: [0, 10]
    unit: times the distance
    doc: Moving a value into the dominant group costs this much more at the centre of interest, so its modelling is massed last (§1, §6).
  value_plan.skin_cost:
    default: 6
    range: [0, 10]
    unit: times the distance
    doc: Moving a value into the dominant group costs this much more on skin, so the face keeps its modelling (§1).
  planes.shading:
    default: 0.5
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rule that darkens facial planes turned from the light (the light direction comes from the face's shading).
  coi.reach:
    default: 0.35
    range: [0.15, 0.6]
    unit: share of the image's farthest distance
    doc: Distance from the centre of interest within which it counts as near.
  edges.equal_below:
    default: 0.08
    range: [0.04, 0.2]
    unit: value (0..1)
    doc: A value difference below this reads as equal values, and the edge is lost.
  strokes.opposing:
    default: 0.6
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rules that break stroke direction with opposing strokes.
  colour.shadow_greying:
    default: 0.9
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rule that greys the shadows with their complement.
  colour.shadow_colour_kept:
    default: 1
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rule that keeps part of a quiet colour (chroma not vivid) in the deepest shadow (value deep) against the greying (colour.shadow_greying); 0 greys it like every shadow.
  colour.feature_colour_kept:
    default: 1
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rule that keeps the lips' and the eyes' own colour in their darks near the centre of interest against the greying of the shadows (colour.shadow_greying); 0 greys them like every shadow.
  colour.strong_shadow_chroma:
    default: 1.15
    range: [0.35, 1.65]
    unit: times the lit skin's chroma
    doc: A shadow's colour this strong against the flesh in the light (the percept chroma_to_light) is half strong, half quiet (the terms stronger and quieter cross over 0.35 either side); grey-the-shadows greys the strong, quiet-shadows-keep-their-colour leaves the quiet at their chroma (§3, no strong colour in the shadows). 0.35 greys every shadow but the near-grey.
  colour.intensity:
    default: 0.3
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rule that pushes already vivid colour further.
  colour.complement_greying:
    default: 0.8
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rule that greys the dominant colour's complement away from the centre of interest.
  strokes.dabbing:
    default: 0.2
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rule that breaks the light into short dabs of colour.
  core.emphasis:
    default: 0.8
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rule that stresses the core with its strongest colour (raise it to widen the core for effect, docs/painter-knowledge.md §3).
  background.recession:
    default: 0.6
    range: [0, 1]
    unit: rule weight
    doc: Weight of the rule that makes any background recede (busy and far backgrounds recede fully).
  drama:
    default: 0
    range: [-1, 1]
    unit: -1 .. +1
    doc: Stronger light-shadow contrast and more broken strokes (a higher-level construct).
    combines: {value_plan.shadow_darkening: 0.15, value_plan.contrast: 0.45, strokes.opposing: 0.3, colour.intensity: 0.3}
  finish:
    default: 0
    range: [-1, 1]
    unit: -1 .. +1
    doc: How far the centre of interest's detail reaches, and how finely equal values are told apart.
    combines: {coi.reach: 0.15, edges.equal_below: -0.03}
  looseness:
    default: 0
    range: [-1, 1]
    unit: -1 .. +1
    doc: Looser painting, strokes that run on across colour changes and lost edges, melt and blend wet into wet more and leave more unrefined (+1), or tighter (-1) (a higher-level construct).
    combines: {brush.stop_delta_e: 8, edges.lost_reach: 8, edges.melt: 0.1, edges.shadow_melt: 0.5, edges.most_melt: 0.2, layers.last_detail: 0.25, brush.curvature_memory: 0.15, brush.pickup: 0.2}
  impasto:
    default: 0
    range: [-1, 1]
    unit: -1 .. +1
    doc: Thicker paint with stronger relief and bristle marks (+1), or a flat, thin finish (-1, no relief) (a higher-level construct).
    combines: {texture.impasto: 0.3, texture.bristle_opacity: 0.2, texture.canvas: -0.2}
  explain.weak_support:
    default: 0.05
    range: [0, 1]
    unit: activation
    doc: An output whose strongest rule at a pixel fires below this rests on weak support there (a defuzzified value can be strong from a barely firing rule); kbpaint infer --explain and --at warn of it.
