"""braidlang: graph braid groups and collision-free motion planning on graphs.

The mathematics (graphs, configuration spaces, motions, planning, homotopy,
words, presentations, the engine) is a library that knows nothing of the
language; the language (parser, evaluator, builtins), REPL and command line sit
on top of it.

>>> from braidlang import Graph
>>> Graph.segment("a", "v", "b").add_hanging_edge("v", "c").essential_vertices()
['v']
"""
from __future__ import annotations

import importlib

__version__ = "0.1.0"

# name -> module; loaded on first use so that `import braidlang` stays fast
_EXPORTS = {
    "Graph": "graph", "GraphError": "graph", "Step": "graph",
    "Motion": "motion", "MotionError": "motion",
    "Word": "words", "Presentation": "presentation", "Generator": "presentation",
    "plan_motion": "planning", "PlanningError": "planning",
    "makespan_lower_bound": "planning", "Schedule": "schedule",  # m.schedule() makes one
    "ScheduleError": "schedule",
    "is_null_homotopic": "homotopy", "are_homotopic": "homotopy", "normal_form": "homotopy",
    "braid_group": "groups", "pure_braid_group": "groups", "BraidGroupError": "groups",
    "PresentationError": "presentation", "UndecidedError": "word_problem",
    "InterchangeError": "interchange",
    "Session": "session", "BraidlangError": "errors",
}

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name: str):
    mod = _EXPORTS.get(name)
    if mod is None:
        raise AttributeError(f"module 'braidlang' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"braidlang.{mod}"), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
