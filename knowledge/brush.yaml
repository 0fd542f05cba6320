# How the renderer lays paint (docs/painter-knowledge.md §1, §2, §4, §7, §8; docs/renderer.md).
# The planner and the rasteriser read these; a style or `--set` moves them like any other.
parameters:
  # -- layers: coarse to fine ------------------------------------------------
  layers.count:
    default: 5
    range: [1, 7]
    unit: layers
    doc: Brush sizes from the largest to the smallest; the first layer covers the canvas (§1, large masses first).
  layers.largest:
    default: 0.045
    range: [0.01, 0.15]
    unit: fraction of the long side
    doc: Radius of the first layer's brush.
  layers.size_ratio:
    default: 0.5
    range: [0.3, 0.8]
    unit: times the previous radius
    doc: Each layer's brush radius is this share of the layer before's.
  layers.smallest:
    default: 0.0015
    range: [0.0005, 0.01]
    unit: fraction of the long side
    doc: No brush is smaller than this.
  layers.spacing:
    default: 0.9
    range: [0.3, 2]
    unit: brush radii
    doc: Distance between the strokes' starting points on a layer's jittered grid.
  layers.jitter:
    default: 0.5
    range: [0, 1]
    unit: grid steps
    doc: How far a stroke's starting point strays from its place on the layer's grid, either way; no mechanical rows.
  layers.first_detail:
    default: 0.3
    range: [-1, 1]
    unit: detail (0..1)
    doc: The detail a pixel must ask for to get strokes of the second layer; every layer after asks for more, up to layers.last_detail.
  layers.last_detail:
    default: 0.7
    range: [0, 1.5]
    unit: detail (0..1)
    doc: The detail a pixel must ask for to get strokes of the finest layer (§6, detail where the centre of interest is).
  layers.repaint_delta_e:
    default: 8
    range: [1, 40]
    unit: CIELAB ΔE
    doc: A finer layer paints only where the canvas so far differs this much from the photo seen at its brush size (Hertzmann's criterion), and layers.repaint_spare more where less detail is asked.
  layers.repaint_spare:
    default: 3
    range: [0, 40]
    unit: CIELAB ΔE at detail 0
    doc: Where less detail is asked, a finer layer lets the planes the layers before laid stand that much more different from the photo before it repaints them, layers.repaint_delta_e + this x (1 - detail); away from the centre of interest the big planes are left simplified rather than broken up into small strokes (§1 simplify, §6 less detail away from the centre of interest). It trades against the likeness where the shadow side holds the face's shape; on the side-lit sitter (face mesh, median of seeds 0-11) the landmarks lie 2.39% of the inter-ocular distance off at 0, 2.60% at 3 and 2.71% at 6, while on the astronaut the finer layers lay 0.94 (3) and 0.89 (6) times as many strokes on the face's planes. Over the eight colour portraits (medians of seeds 0-5, painted with the mesh) the landmarks lie a mean 1.90% off at 0 and 2.01% at 3, with 0.93 times as many strokes on the face's planes at 3 (32.5 against 34.9 per 10,000 px², seed 0).
  layers.shadow_first:
    default: 1
    range: [0, 1]
    unit: switch (1 shadow to light, 0 light to shadow)
    doc: On the first layer the background goes down first, then the figure's masses from the shadow to the light (1) or the other way (0).
  layers.mass_merge:
    default: 0.5
    range: [0, 4]
    unit: brush radii
    doc: Each layer squints at the painted value (perception's squint) over this many of its brush radii, never finer than perception.fine_size, and sees its masses (dark, middle, light) with smaller islands merged into their surroundings; its strokes stay inside those masses and take the step of theirs nearest to the value seen at that squint, so that a lit cheek beside dark hair and the eye is painted in the cheek's value, not in the darker step the brush's blur of them would choose (§1, the tone maps recomputed at each level's squint; finer gradations sit inside the masses).
  layers.cover:
    default: 0.5
    range: [0, 1]
    unit: share of the ground covered
    doc: A finer layer paints wherever the layers before covered less than this share of the ground (and the painting there differs from the photo), whatever the detail asks; the holes a broad brush leaves between masses are filled, the ground does not show through a face; 0 leaves them bare.
  layers.shadow_cover:
    default: 1
    range: [0, 1]
    unit: share of the ground covered
    doc: In the figure's shadow, away from the detail and the features to be drawn, a finer layer paints wherever the layers before covered less than this share of the ground (layers.cover elsewhere); the light ground glinting through a shadow is texture, and a shadow has none (§3).
  layers.economy:
    default: 8
    range: [0, 40]
    unit: CIELAB ΔE
    doc: On a finer layer a stroke is left out where a stroke of the same layer already lies at its start in a colour within this of its own; a plane is laid with a few strokes, not the same stroke over and over (§1, §7); 0 keeps every stroke.
  layers.cut_in:
    default: 2
    range: [0, 7]
    unit: layers
    doc: Up to this layer a mass the brush can hold that is still painted in another mass's value is laid in, whatever the detail there (a shadow shape is a value, not a detail, §1).
  layers.step_cut_in:
    default: 2
    range: [0, 7]
    unit: layers
    doc: Up to this layer a place where the brush sees the dark group, painted in another of its steps (value_plan.steps) than the one the brush sees there, is laid in when that step lies nearer the photo there than the paint does, whatever the detail there. The dark steps lie drawn together (value_plan.dark_range) closer than layers.repaint_delta_e, so once a broad brush has averaged a black beard with the shadowed skin around it the finer layers would never restore it; the finer gradations inside a mass are values too (§1). In the middle and light groups the steps lie farther apart than the repaint criterion, which finds them. 0 lays in the masses only (layers.cut_in).
  layers.cut_in_melt:
    default: 0.4
    range: [0, 2]
    unit: brush half-widths
    doc: A stroke that lays in a mass (not a detail) has its outline melted this much more; a mass shape, not a drawn edge.
  # -- the stroke's path ----------------------------------------------------
  brush.segments:
    default: 8
    range: [1, 32]
    unit: segments of one radius
    doc: The longest stroke (stroke_length 1) has this many segments, each one brush radius long.
  brush.stop_delta_e:
    default: 8
    range: [2, 60]
    unit: CIELAB ΔE
    doc: "A stroke stops where the photo under it differs this much from its colour (on a lost edge it reaches farther, edges.lost_reach); below one of the nine values' steps, so a stroke does not drag one value across the next (with the face mesh, median landmark error over eight shared photos and five seeds 2.12% of the inter-ocular distance at 8, 2.36% at 14)."
  brush.curvature_memory:
    default: 0.6
    range: [0, 1]
    unit: share
    doc: How much of its direction a growing stroke keeps at each segment; the rest turns to the local structure (§7, strokes follow the form).
  brush.opposing_jitter:
    default: 0.2
    range: [0, 1]
    unit: radians
    doc: Spread of the angle of an opposing stroke around the perpendicular (§7, breaking the direction).
  brush.pull_back:
    default: 0.5
    range: [0, 1]
    unit: share of the strokes
    doc: Share of the strokes pulled one way along the structure they follow (from right to left where it is not vertical), the rest the other way; 0.5 a painter who pulls both ways, 0 or 1 one hand's habit (§7).
  brush.dab:
    default: 0.5
    range: [0.1, 2]
    unit: brush radii
    doc: Length of a stroke that could not grow at all (a dab).
  brush.flat_layers:
    default: 2
    range: [0, 7]
    unit: layers
    doc: The first layers are painted with a flat brush (square-ended marks, the big planes laid in), the next with a filbert, the rest with a round one.
  brush.filbert_layers:
    default: 4
    range: [0, 7]
    unit: layers
    doc: Layers from brush.flat_layers up to this one are painted with a filbert (an oval end, the planes turned); after it a round brush.
  brush.flat_end:
    default: 0.7
    range: [0, 1]
    unit: half-widths
    doc: How far a flat brush's square end reaches past the stroke's last and first node.
  brush.filbert_end:
    default: 0.7
    range: [0, 1]
    unit: half-widths
    doc: How far a filbert's oval end reaches past the stroke's end nodes (1 is as round as a round brush's cap).
  brush.band_overlap:
    default: 0.25
    range: [0, 2]
    unit: brush radii
    doc: A stroke is no wider than its value band (dark, middle or light) is around it, plus this overlap into the next; the brush fits the mass it paints (§1).
  # -- pressure, width and paint load ---------------------------------------
  brush.width_floor:
    default: 0.55
    range: [0.1, 1]
    unit: share of the full width
    doc: A stroke's width at zero pressure; at full pressure it has the full width of its brush.
  brush.start_floor:
    default: 0.55
    range: [0, 1]
    unit: pressure (0..1)
    doc: The pressure a stroke starts with at start_pressure 0 (full at start_pressure 1).
  brush.end_pressure:
    default: 0.85
    range: [0, 1]
    unit: pressure (0..1)
    doc: The pressure at a stroke's end where it does not lift off (lift_off 0).
  brush.lift_depth:
    default: 0.65
    range: [0, 1]
    unit: pressure (0..1)
    doc: How much lower the end pressure is at lift_off 1.
  brush.sees:
    default: 0.5
    range: [0.1, 2]
    unit: brush radii
    doc: A brush sees the photo blurred by this share of its radius (Gaussian sigma); its colour is what it sees. Its value is not that blur's, which mixes in the darks and lights around it, but the step of its level mass nearest to the painted value at the level's own squint (layers.mass_merge), which keeps a plane's value to its edges.
  brush.stops_at:
    default: 0.166667
    range: [0.05, 1]
    unit: brush radii
    doc: A growing stroke compares its colour with the photo blurred by this share of its radius, sharper than the brush sees, so it stops before smearing an edge.
  brush.opacity:
    default: 0.9
    range: [0.1, 1]
    unit: alpha
    doc: Opacity of a stroke on the figure.
  brush.background_opacity:
    default: 0.78
    range: [0.1, 1]
    unit: alpha
    doc: Opacity of a stroke on the background, thinner paint behind the figure (§8).
  brush.dry_end:
    default: 0.7
    range: [0, 1]
    unit: share of the opacity
    doc: How much paint a stroke has lost at its end at lift_off 1; it runs out into broken bristle marks (§4, a lost edge lifts off dry).
  brush.dry_from:
    default: 0.4
    range: [0, 0.95]
    unit: share of the stroke's length
    doc: A stroke that runs dry starts losing its paint this far along.
  brush.shadow_dry:
    default: 0.5
    range: [0, 1]
    unit: share of brush.dry_end
    doc: A stroke laid in the figure's shadow (the percept tone_shadow 1 where it starts) runs this share as dry as one in the light, fewer broken dry-brush marks (§3, no texture in shadows); 0 it stays loaded to its end (the shadow's colour then shows fuller). The features to be drawn (the percept feature) run dry as in the light.
  brush.pickup:
    default: 0.8
    range: [0, 1]
    unit: share of the colour
    doc: Wet into wet. A stroke picks up the wet paint it is dragged over and carries it along, so it blends into the strokes beneath towards its end; this is how a painter loses an edge (§4). This is the share of its colour that the carried paint makes up once the brush has taken it up (brush.pickup_length). It scales with how soft the stroke's edges are (1 - edge_hardness at its softest node), so a stroke on a found edge stays clean. It starts in its own colour, and bare ground gives nothing. The drawn features and the highlights pick up none, since they are laid crisp. 0 keeps every stroke in its own colour. On the skin away from the features of eight shared photos (seed 0, working size), the share of places where the painting steps by more than 6 ΔE over 0.4% of the long side falls by 2.0 to 3.6 points at 0.8 against 0 (warm-key 0.297 to 0.266, side-lit 0.371 to 0.335; the photos 0.176 and 0.310). The face mesh finds the landmarks as near the photo's (mean over the eight photos and seeds 0-4 2.59% of the inter-ocular distance both ways; elderly 3.20 to 3.68, studio 2.86 to 2.54). The cost is about a sixth more time to render (kbpaint render of the side-lit sitter's strokes at 1,000 px, median 4.5 s against 3.9 s).
  brush.pickup_length:
    default: 1.5
    range: [0.1, 20]
    unit: stroke widths
    doc: How far a stroke travels while the paint it carries turns to the wet paint beneath; by this distance about two thirds of it has. Short dabs barely blend and long pulls blend most (brush.pickup).
  # -- lost and found edges -------------------------------------------------
  edges.found_hardness:
    default: 0.6
    range: [0, 1]
    unit: edge_hardness (0..1)
    doc: A strong photo edge this hard or harder is found, strokes stop against it (§4).
  edges.found_strength:
    default: 0.3
    range: [0, 1]
    unit: edge_strength (0..1)
    doc: A photo edge this strong or stronger counts as an edge a stroke can stop at.
  edges.along_found:
    default: 1
    range: [0, 1]
    unit: switch (1 along it, 0 a dab)
    doc: "A stroke that starts on a found edge runs along it while the photo there keeps its colour, drawing the edge (the lids, the line between the lips, a silhouette) as a line (1), or stops at once and is laid as a dab (0); a stroke that starts off a found edge stops against it either way (§4, found edges; §6, the features drawn). On the greyscale print and the warm-key sitter (seed 0, working size) the share of the drawn features' strokes that are dabs (shorter than 0.6 of their width) falls from 44% and 34% at 0 to 22% and 17% at 1, the finest layer's from 80% and 85% to 74% and 77%: a lid is drawn with strokes rather than a string of dots. The face mesh finds the landmarks as near the photo's either way (eight colour portraits, seeds 0-2, mean 1.97% of the inter-ocular distance at both)."
  edges.found_overlap:
    default: 0.15
    range: [0, 4]
    unit: brush radii
    doc: A stroke beside a found edge is no wider than its distance to the edge plus this overlap, so it is laid against the edge rather than across it (a found edge is cut in, crisp; §4). Large values leave the width to the value bands alone.
  edges.lost_reach:
    default: 12
    range: [0, 80]
    unit: CIELAB ΔE
    doc: On a lost edge (edge_hardness 0) a stroke carries on this much farther in colour difference before it stops, so it crosses the edge (§4, lost edges).
  edges.melt:
    default: 0.15
    range: [0, 1]
    unit: brush half-widths
    doc: How far a stroke's edge is blurred where edge_hardness is 0 (a melted edge); found edges stay crisp (§4).
  edges.shadow_melt:
    default: 1
    range: [0, 2]
    unit: brush half-widths
    doc: A stroke laid in the figure's shadow (the percept tone_shadow 1 where it starts) has its outline melted this much more where its edges are soft, so the shadow's strokes merge into one quiet shape (§3, shadows have softer edges and no detail); found edges stay crisp, and so do the features to be drawn (the percept feature).
  edges.most_melt:
    default: 0.3
    range: [0, 2]
    unit: brush half-widths
    doc: However many reasons a stroke off the skin has to melt (a lost edge, edges.melt; a receding background, background.melt; a mass laid in, layers.cut_in_melt; the shadow, edges.shadow_melt), its outline is melted at most this much, so that it stays a mark of paint, its edge softened and its body whole; the passage is blended by the strokes' overlap and their wet pickup, not blurred (§4, lost edges). Past about half a width the reasons add up to a stroke narrower than its own blur, and a dark ground, the hair or the clothes' shadows read as an out-of-focus photograph. The flesh is blended smooth (its shadows one quiet shape, §3), its melting unbounded. 2 leaves the sum unbounded everywhere (at most 1.9 with the shipped values).
  # -- colour ---------------------------------------------------------------
  colour.temperature_shift:
    default: 9
    range: [0, 30]
    unit: CIELAB units
    doc: How far temperature +1 (or -1) moves a stroke's colour along the warm-cool axis (§2).
  colour.shift_reach:
    default: 0.25
    range: [0, 10]
    unit: share of the colour's chroma
    doc: The temperature shift's part against a colour's own hue, the part that greys it, takes off at most this share of its chroma (CIELAB C*); the rest of the shift, across the hue, is kept, so a greyed shadow on the skin turns cooler and stays flesh rather than being pushed through grey to blue (§2, warm light and cool shadow; §5, more subtle colour in the darks than the photo shows). 1 lets a shift grey a colour to neutral, 10 shifts colourful and grey colours alike.
  colour.core_chroma:
    default: 0.35
    range: [0, 1]
    unit: share of the chroma
    doc: How much core_emphasis 1 raises the chroma in the core (§3).
  colour.most_chroma:
    default: 1.3
    range: [1, 4]
    unit: times the photo's chroma
    doc: However chroma_scale and the core's emphasis combine, a stroke is never more saturated than this many times the photo's colour seen at its size (the lips and the core are intensified, not made garish; §2, §3).
  colour.skin_chroma:
    default: 0.75
    range: [0, 1.3]
    unit: times the photo's chroma
    doc: On the skin, however the rules grey a colour and the temperature, the borrowed colour and a receding background move it, a stroke keeps at least this share of the photo's chroma seen at its size, or of the lit skin's if that is less, its hue kept (a greyed flesh shadow stays flesh rather than turning to a grey that reads as dirt or stubble, and is no stronger than the light; §2 greying with the complement, §3 no strong colour in shadows, respect for the sitter). 0 leaves the greying unbounded.
  colour.feature_chroma:
    default: 0.9
    range: [0, 1.3]
    unit: times the photo's chroma
    doc: On the features to be drawn (the percept feature, the eyes and lids, brows, nose and mouth), a stroke keeps at least this share of the photo's own chroma seen at its size, whatever the lit skin's (colour.skin_chroma elsewhere on the skin); a lid's colour, the eye's make-up and the nostril's warm dark are local colours drawn as they are, not a shadow plane greyed (§2, §3 the shadows' colour; §6 the features drawn). 0 leaves them to colour.skin_chroma.
  colour.hair_chroma:
    default: 0.75
    range: [0, 1.3]
    unit: times the photo's chroma
    doc: On the hair (the object map's hair), however the rules grey a colour in shadow and the temperature and a receding background move it, a stroke keeps at least this share of the photo's own chroma seen at its size, its hue kept; blonde, red or grey hair is part of the likeness, and a shadow greys it with its complement rather than dirtying it to a brown-black (§2 greying with the complement, §3 no strong colour in shadows). 0 leaves the greying unbounded.
  colour.teeth_mass:
    default: 0.01
    range: [0, 0.05]
    unit: fraction of the long side
    doc: The teeth showing between parted lips (the percept teeth) are painted as one light shape, not tooth by tooth; a stroke on them takes the photo's colour and the painted value seen over the teeth alone within this distance, so the dark gaps between them are not painted and a smile does not read as braces (simplify and leave out what is irrelevant; §6 the features drawn, elsewhere suggested). 0 paints them as the photo shows them.
  colour.borrowing:
    default: 0.5
    range: [0, 1]
    unit: share
    doc: How far borrowed_colour 1 moves a shadow's hue and chroma to the clothing's (§3).
  colour.pulled_chroma:
    default: 1
    range: [1, 10]
    unit: times the colour's own chroma
    doc: The clothing's colour (colour.borrowing) and the palette's (colour.palette_pull) turn a stroke's hue towards their own but leave it at most this many times the chroma (CIELAB C*) the rules gave it, so a shadow the rules greyed stays greyed (§3, no strong colour in shadows) while it picks up the clothing's colour and the palette's hues. 10 lets them saturate it again towards the photo's own colours.
  colour.palette_pull:
    default: 0.5
    range: [0, 1]
    unit: share
    doc: How far a stroke's hue and chroma move to the nearest colour of its mass's palette (§2, palettes decided before painting).
  colour.palette_window:
    default: 15
    range: [1, 100]
    unit: CIELAB L*
    doc: Palette colours within this of a stroke's value are its candidates, value first (§1).
  colour.palette_reach:
    default: 25
    range: [1, 100]
    unit: CIELAB ΔE
    doc: A palette colour this far from what the photo shows pulls only 1/e as much.
  # -- the background -------------------------------------------------------
  background.merge:
    default: 0.7
    range: [0, 1]
    unit: share
    doc: How far background_treatment 1 moves a colour to the broad, greyed colour of its surroundings (§8).
  background.broad_chroma:
    default: 0.6
    range: [0, 1]
    unit: share of the chroma
    doc: The broad colour a receding background merges into keeps this share of its chroma.
  background.merge_sees:
    default: 0.5
    range: [0.1, 2]
    unit: radii of the largest brush
    doc: The broad colour a receding background merges into is the photo seen at this blur, in radii of the first brush; larger, the background's colours melt into fewer.
  background.texture_loss:
    default: 0.8
    range: [0, 1]
    unit: share of the bristle marks
    doc: A stroke on a fully receding background (background_treatment 1) loses this share of its bristle marks, a calm passage (§8).
  background.melt:
    default: 0.35
    range: [0, 1]
    unit: brush half-widths
    doc: A stroke on a fully receding background has its outline melted this much more, so the background's strokes merge (§8).
  # -- highlights -----------------------------------------------------------
  highlights.threshold:
    default: 0.55
    range: [0, 1]
    unit: highlight (0..1)
    doc: A peak of the highlight annotation this strong gets a highlight stroke (§2, only where they really are).
  highlights.count:
    default: 24
    range: [0, 5000]
    unit: strokes
    doc: At most this many highlights, the strongest first (§2, sparingly).
  highlights.spacing:
    default: 0.02
    range: [0, 0.2]
    unit: fraction of the long side
    doc: A highlight is the strongest peak within this distance; the weaker ones near it are left to it, so that a glint is one touch, not a cluster of dots (§2, sparingly).
  highlights.lift:
    default: 6
    range: [0, 30]
    unit: CIELAB L*
    doc: A highlight is this much lighter than the colour it sits on.
  highlights.sees:
    default: 0.5
    range: [0.3, 5]
    unit: working pixels
    doc: A highlight's colour is the photo's seen at this blur, a sharp one (the light source mirrored on the surface is small and bright).
  highlights.size:
    default: 0.004
    range: [0.0005, 0.03]
    unit: fraction of the long side
    doc: The width of a highlight where it is laid; it tapers to half that, and is as long as it is wide.
  highlights.taper:
    default: 0.5
    range: [0.1, 1]
    unit: share of its width
    doc: A highlight ends this much narrower than it starts.
  highlights.pressure:
    default: 0.9
    range: [0, 1]
    unit: pressure (0..1)
    doc: The pressure a highlight is laid with, a confident touch.
  highlights.end_pressure:
    default: 0.3
    range: [0, 1]
    unit: pressure (0..1)
    doc: The pressure a highlight lifts off with.
  # -- drawing the features (renderer/drawing.py) --------------------------------
  features.draw:
    default: 1
    range: [0, 1]
    unit: switch (0 off, 1 on)
    doc: Draw the face's features (eyes and lids, brows, nose, mouth) with small strokes along their contours after the layers (§6, features drawn at the centre of interest); 0 leaves them to the layers.
  features.threshold:
    default: 0.5
    range: [0, 1]
    unit: feature (0..1)
    doc: Where the feature percept is at least this, a feature is drawn.
  features.least_detail:
    default: 0.5
    range: [0, 1]
    unit: detail (0..1)
    doc: Only where the detail annotation asks for at least this are features drawn; elsewhere they stay suggested (§6, detail at the centre of interest).
  features.size:
    default: 0.0022
    range: [0.0005, 0.02]
    unit: fraction of the long side
    doc: The drawing brush's radius.
  features.spacing:
    default: 1.2
    range: [0.3, 6]
    unit: brush radii
    doc: Distance between the places a drawn stroke may start.
  features.delta_e:
    default: 10
    range: [0, 100]
    unit: CIELAB ΔE
    doc: A feature is drawn only where the painting so far misses the drawn colour by more than this (the layers may have drawn it already).
  features.sees:
    default: 0.7
    range: [0.3, 5]
    unit: brush radii
    doc: A drawn stroke's colour is what the annotations give at this blur of the photo and painted value.
  features.lit_from:
    default: 0.5
    range: [0, 1]
    unit: tone_light (0..1)
    doc: Skin this much in the light tone or more is the lit skin whose light the drawing brush restores.
  features.restore_light:
    default: 15
    range: [0, 100]
    unit: CIELAB L*
    doc: Where the layers left the lit skin this much darker than its light, the drawing brush restores it (respect for the sitter; KNOWLEDGE §1, a portrait does not age or dirty its sitter's face); 100 leaves it.
  features.segments:
    default: 4
    range: [1, 16]
    unit: segments
    doc: The most segments (each one radius long) a drawn stroke follows a contour for.
  features.opacity:
    default: 0.9
    range: [0, 1]
    unit: opacity
    doc: A drawn stroke's opacity.
  # -- the hair's strands ---------------------------------------------------
  strands.draw:
    default: 1
    range: [0, 1]
    unit: switch (0 off, 1 on)
    doc: After the layers, draw the light strands the photo shows on the hair with a few thin strokes along them (§1 simplify, the hair a mass with its strands suggested; §6 detail at the centre of interest). White or fair hair over the scalp is laid in by the masses in its mean colour, the scalp's warmth mixed in, and reads as skin; its strands say hair. 0 leaves the hair to the layers.
  strands.least_detail:
    default: 0.5
    range: [0, 1]
    unit: detail (0..1)
    doc: Only where the detail annotation asks for at least this are strands drawn; elsewhere the hair stays a simplified mass (§6, detail at the centre of interest).
  strands.shadow_from:
    default: 0.5
    range: [0, 1]
    unit: tone_shadow (0..1)
    doc: No strand is drawn where the hair is this much in the shadow tone or more (§3, no texture and no detail in shadows).
  strands.fair_from:
    default: 40
    range: [0, 100]
    unit: CIELAB L*
    doc: Strands are drawn on fair hair, where the hair beside a strand (the photo at its size, the lighter side) is at least this light; there the masses paint the hair in the scalp's value and its strands say hair. A light line in dark hair (the parting, a lock's sheen) is left to the masses and the highlights (§1, simplify). 0 draws on any hair.
  strands.skin_margin:
    default: 0
    range: [-100, 100]
    unit: CIELAB ΔE
    doc: Strands are drawn where the photo around a strand (seen at strands.surround radii) is nearer the hair's colour (its median on the object map's hair) than the lit skin's by at least this much; where the object map's hair reaches over the forehead, the forehead's lines are not drawn as strands. -100 draws on any hair.
  strands.size:
    default: 0.0012
    range: [0.0003, 0.01]
    unit: fraction of the long side
    doc: A strand's brush radius; it sees the photo at this size.
  strands.spacing:
    default: 2
    range: [1, 20]
    unit: strands.size radii
    doc: Distance between the places a strand may start; larger draws fewer, the hair more simplified.
  strands.contrast:
    default: 2
    range: [0, 50]
    unit: CIELAB L*
    doc: A strand starts where the photo seen at its size is at least this much lighter than the hair on both sides of it (strands.surround), and only where the painting so far is darker than the strand by as much.
  strands.surround:
    default: 4
    range: [1.5, 20]
    unit: strands.size radii
    doc: A strand is a line of light, lighter than the hair on both sides of it this many radii away across the way it runs (the image structure), not the light side of an edge; strands start and run at least as far inside the hair (the object map's hair).
  strands.lift:
    default: 2
    range: [0, 6]
    unit: times the strand's contrast
    doc: A strand is painted in the hair's painted value at its size (the layers' value) lifted by this many times its contrast in the photo, in the photo's own hue and chroma there; a strand of light is stated a little more clearly than the photo shows it, as a painter draws it with one loaded touch (§1 simplify, state the important).
  strands.segments:
    default: 24
    range: [1, 32]
    unit: strands.size radii
    doc: The most segments (each one radius long) a strand follows the hair's structure for; it stops sooner where the photo leaves its colour (brush.stop_delta_e) or the hair ends.
  strands.straightness:
    default: 0.85
    range: [0, 1]
    unit: share
    doc: How much of its direction a strand keeps at each segment (brush.curvature_memory for the layers); the rest turns to the hair's structure, which curls at the strand's fine size; a strand sweeps in a gentle curve rather than following every kink.
  strands.opacity:
    default: 0.7
    range: [0, 1]
    unit: opacity
    doc: A strand's opacity; the mass beneath shows through.
  # -- marks and canvas -----------------------------------------------------
  texture.bristles:
    default: 4
    range: [0, 16]
    unit: streaks
    doc: Bristle streaks along each stroke, a little lighter and darker than its colour.
  texture.bristle_spread:
    default: 0.38
    range: [0, 0.5]
    unit: share of the width
    doc: Bristle streaks lie within this share of the stroke's width either side of its middle.
  texture.bristle_shade:
    default: 0.08
    range: [0, 0.5]
    unit: share of the colour
    doc: A bristle streak is up to this much darker or lighter than the stroke's colour.
  texture.bristle_width:
    default: 0.12
    range: [0.01, 0.5]
    unit: share of the width
    doc: The widest bristle streak; the others are down to 40% of this.
  texture.bristle_thinnest:
    default: 0.4
    range: [0.05, 1]
    unit: share of texture.bristle_width
    doc: The thinnest bristle streak; the others lie between it and the widest.
  texture.bristle_opacity:
    default: 0.35
    range: [0, 1]
    unit: share of the opacity
    doc: Opacity of a bristle streak, relative to its stroke's.
  texture.floor:
    default: 0.1
    range: [0, 1]
    unit: share of the bristle marks
    doc: A stroke's bristle marks show fully where detail is 1 and this share where detail is 0, so the shadows and the far passages stay quiet (§3, no texture in shadows; §6).
  texture.shadow_loss:
    default: 1.0
    range: [0, 1]
    unit: share of the bristle marks
    doc: A stroke laid in the shadow (the percept tone_shadow 1 where it starts) loses this share of its bristle marks (§3, no texture in shadows).
  texture.light_gain:
    default: 1
    range: [0, 4]
    unit: share of the detail added
    doc: On the lit skin (the percepts skin and tone_light) a stroke's bristle marks show as if the detail there were this much higher (1 twice as high, up to texture's full strength); the paint's texture goes in the light, not the shadow (§3).
  texture.impasto:
    default: 0.3
    range: [0, 1]
    unit: strength
    doc: How much the paint's relief shows, the strokes' bodies and bristle ridges lit by a raking light; 0 a flat print (§7, paint you can feel).
  texture.body:
    default: 0.55
    range: [0.2, 0.55]
    unit: height (0..1)
    doc: How thick one layer of paint stands in the relief (a stroke's body); the canvas weave shows through where the paint is thinner than this.
  texture.ridge:
    default: 0.12
    range: [0, 0.45]
    unit: height (0..1)
    doc: How much higher than a stroke's body (texture.body) its bristle ridges stand in the paint's relief.
  texture.streaks_from:
    default: 3
    range: [0, 50]
    unit: output pixels
    doc: Strokes narrower than this at the size they are rendered at show no bristle streaks (a small brush leaves a smooth mark).
  texture.relief:
    default: 25
    range: [1, 100]
    unit: slope to a full shade
    doc: How steeply the relief must rise, in height per thousandth of the long side, to be fully lit or fully shaded.
  texture.relief_light:
    default: 0.35
    range: [0, 1]
    unit: share of the way to white
    doc: How far a slope of paint facing the raking light fully is lightened towards white (the sheen on the ridges).
  texture.relief_shadow:
    default: 0.45
    range: [0, 1]
    unit: share of the way to black
    doc: How far a slope of paint turned fully away from the raking light is darkened towards black (the ridges' shadows).
  texture.ridge_round:
    default: 1
    range: [0, 10]
    unit: thousandths of the long side
    doc: How rounded the paint's ridges are in the relief (the height map seen at this blur); 0 sharp-edged ridges.
  texture.weave_depth:
    default: 0.3
    range: [0, 0.45]
    unit: height
    doc: How deep the canvas weave is where it shows.
  texture.light_angle:
    default: 135
    range: [0, 360]
    unit: degrees (0 from the right, 90 from above)
    doc: Where the raking light on the paint's surface comes from.
  texture.canvas:
    default: 0.3
    range: [0, 1]
    unit: strength
    doc: How much of the canvas weave shows where the paint is thin or the ground is bare.
  texture.weave:
    default: 0.004
    range: [0.0005, 0.05]
    unit: fraction of the long side
    doc: The period of the canvas weave.
  canvas.ground_red:
    default: 0.93
    range: [0, 1]
    unit: sRGB
    doc: The canvas ground showing between strokes, red (a primed, warm off-white by default; `--ground` sets all three).
  canvas.ground_green:
    default: 0.9
    range: [0, 1]
    unit: sRGB
    doc: The canvas ground, green.
  canvas.ground_blue:
    default: 0.84
    range: [0, 1]
    unit: sRGB
    doc: The canvas ground, blue.
