"""Perception: from a portrait photograph to the painter's maps and the percepts the rules read.

It knows nothing of the rules; its output (:class:`~.analysis.Analysis`) is arrays by name.
"""
