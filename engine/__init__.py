"""kbpaint's engine: the fuzzy knowledge core (and, beside it, perception).

Public API::

    load_knowledge(paths, *, style=None, params=None) -> KnowledgeBase
    KnowledgeBase.infer(percepts) -> Inference
    Inference.outputs[name], Inference.firing[rule_id]
"""
from .errors import KbpaintError, Location, Problem
from .fuzzy.knowledge_base import Inference, KnowledgeBase, check_knowledge, load_knowledge, shipped_knowledge

__all__ = ["KbpaintError", "Location", "Problem", "Inference", "KnowledgeBase", "check_knowledge",
           "load_knowledge", "shipped_knowledge"]
