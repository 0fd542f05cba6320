"""kbpaint's engine: the fuzzy knowledge core (and, beside it, perception and the annotations).

Public API::

    load_knowledge(paths, *, style=None, params=None) -> KnowledgeBase
    KnowledgeBase.infer(percepts) -> Inference
    Inference.outputs[name], Inference.firing[rule_id]

The names are imported on first use, so that ``kbpaint.engine.errors`` and
``kbpaint.engine.files`` load without the fuzzy core (and its compiled kernel).
"""
from __future__ import annotations

from importlib import import_module

_LAZY = {"KbpaintError": "errors", "Location": "errors", "Problem": "errors",
         "Inference": "fuzzy.knowledge_base", "KnowledgeBase": "fuzzy.knowledge_base",
         "check_knowledge": "fuzzy.knowledge_base", "load_knowledge": "fuzzy.knowledge_base",
         "shipped_knowledge": "fuzzy.knowledge_base"}

__all__ = sorted(_LAZY)


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
