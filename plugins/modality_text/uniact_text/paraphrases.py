"""The hand-written paraphrase set (``paraphrases.yaml``): instructions phrased in words the
dataset's templates do not use, labelled with the motion class, side and body part they ask for.
An evaluation set only: it is read by ``held_out_sets`` and by nothing that trains."""

from __future__ import annotations

from functools import cache
from importlib import resources
from typing import Any

from uniact_core.errors import UniactInputError

SIDES = ("left", "right", "both", "none")
PARTS = ("arm", "leg", "torso")


def parse(document: Any, where: str = "paraphrases.yaml") -> list[dict[str, Any]]:
    """The set's entries as ``{"input": text, "labels": {"verb", "side", "part"}}``, checked."""
    if not isinstance(document, dict) or not isinstance(document.get("instructions"), list):
        raise UniactInputError(f"{where}: expected a mapping with an 'instructions' list")
    out: list[dict[str, Any]] = []
    seen: set[str] = set()
    for i, item in enumerate(document["instructions"]):
        if not isinstance(item, dict) or not all(isinstance(item.get(k), str) and item[k].strip() for k in ("text", "verb", "side", "part")):
            raise UniactInputError(f"{where}: instruction {i} needs non-empty text, verb, side and part")
        text = " ".join(item["text"].split())
        if item["side"] not in SIDES or item["part"] not in PARTS:
            raise UniactInputError(f"{where}: instruction {i} ({text!r}): side must be one of {SIDES}, part one of {PARTS}")
        if text.lower() in seen:
            raise UniactInputError(f"{where}: instruction {i} ({text!r}) is listed twice")
        seen.add(text.lower())
        out.append({"input": text, "labels": {"verb": item["verb"], "side": item["side"], "part": item["part"]}})
    return out


@cache
def paraphrases() -> tuple[dict[str, Any], ...]:
    import yaml

    source = resources.files("uniact_text").joinpath("paraphrases.yaml").read_text(encoding="utf-8")
    return tuple(parse(yaml.safe_load(source)))
