"""The fuzzy core: the knowledge language, its compiler and the vectorised inference engine.

It knows nothing about painting or photographs.
"""
