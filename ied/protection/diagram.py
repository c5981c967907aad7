"""Draw the relay machine from its transition table, so the picture cannot drift from the
code: Mermaid for docs/protection.md and the README, Graphviz DOT for everything else.
Regenerate with `python -c "from ied.protection.diagram import mermaid; print(mermaid())"`."""

from __future__ import annotations

from collections.abc import Sequence

from ied.protection.machine import INITIAL_STATE, TRANSITIONS, State, Transition


def _labels(transitions: Sequence[Transition]) -> list[str]:
    """'guard / action (priority)'; the priority counts within the source state."""
    rank: dict[State, int] = {}
    labels = []
    for t in transitions:
        rank[t.state] = rank.get(t.state, 0) + 1
        labels.append(f"{t.guard.value} / {t.action.value} ({rank[t.state]})")
    return labels


def mermaid(transitions: Sequence[Transition] = TRANSITIONS) -> str:
    lines = ["stateDiagram-v2", f"    [*] --> {INITIAL_STATE.name}"]
    lines += [f"    {s.name}: {s.name} ({s.value})" for s in State]
    lines += [
        f"    {t.state.name} --> {t.next_state.name}: {label}"
        for t, label in zip(transitions, _labels(transitions), strict=True)
    ]
    return "\n".join(lines) + "\n"


def dot(transitions: Sequence[Transition] = TRANSITIONS) -> str:
    lines = ["digraph relay {", "    rankdir=LR;", '    start [shape=point, label=""];']
    lines += [f'    {s.name} [shape=box, style=rounded, label="{s.name}\\n{s.value}"];'
              for s in State]
    lines.append(f"    start -> {INITIAL_STATE.name};")
    lines += [
        f'    {t.state.name} -> {t.next_state.name} [label="{label}"];'
        for t, label in zip(transitions, _labels(transitions), strict=True)
    ]
    return "\n".join(lines) + "\n}\n"
