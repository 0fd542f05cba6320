"""The stroke renderer: annotations and percepts -> a stroke list -> PNG, SVG, JSON."""
