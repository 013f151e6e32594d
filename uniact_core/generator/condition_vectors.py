"""Condition vectors: ``uniact train generator --condition-vector MODALITY``.

A modality may give one fixed-size vector per input beside its codes
(:meth:`~uniact_core.tokenizer.ModalityTokenizer.condition_vectors`; text: the frozen
all-MiniLM-L6-v2 sentence embedding). A generator trained with it adds a learned linear
projection of that vector to the input embedding of the condition's closing delimiter
(``</text>``). The ids stay the unified vocabulary's and the vector rides on a token every such
prompt already has, so positions, labels and the KV cache are unchanged, a prompt without the
condition gets nothing, and a generator without condition vectors is exactly the paper's.

The projections start at zero (the model begins as one without them) and are saved beside the
model as ``condition_vectors.pt``; the vector is computed from the condition's codes, in
training and in generation alike.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch import nn

from uniact_core.errors import UniactInputError
from uniact_core.vocabulary import UnifiedVocabulary, begin_token, end_token

FILE = "condition_vectors.pt"
#: attribute under which the projections sit on the language model while it trains, so the
#: optimizer updates them; left out of the model's own weights when saved
ATTRIBUTE = "condition_projectors"


class ConditionProjectors(nn.Module):
    """One linear map per modality: its condition vector → the model's hidden size."""

    def __init__(self, sizes: dict[str, int], hidden: int):
        super().__init__()
        self.sizes = dict(sizes)
        self.maps = nn.ModuleDict({m: nn.Linear(n, hidden) for m, n in self.sizes.items()})
        for linear in self.maps.values():
            nn.init.zeros_(linear.weight)
            nn.init.zeros_(linear.bias)

    @classmethod
    def for_vocabulary(cls, vocab: UnifiedVocabulary, modalities: list[str], hidden: int) -> ConditionProjectors:
        return cls(vector_sizes(vocab, modalities), hidden)

    def save(self, directory: Path) -> None:
        torch.save({"sizes": self.sizes, "state": {k: v.float() for k, v in self.state_dict().items()}}, directory / FILE)

    @classmethod
    def load(cls, directory: Path, hidden: int) -> ConditionProjectors:
        if not (directory / FILE).is_file():
            raise UniactInputError(f"{directory}: the generator was trained with condition vectors but {FILE} is missing")
        saved = torch.load(directory / FILE, weights_only=True)
        projectors = cls(saved["sizes"], hidden)
        projectors.load_state_dict(saved["state"])
        return projectors.eval()


def vector_sizes(vocab: UnifiedVocabulary, modalities: list[str]) -> dict[str, int]:
    """Each modality's condition vector width; a one-line error for one that is no condition or gives none."""
    sizes = {}
    for m in modalities:
        if m not in vocab.conditions:
            raise UniactInputError(f"--condition-vector {m}: no installed condition modality {m!r} (have {', '.join(vocab.conditions)})")
        sizes[m] = int(vocab.tokenizer(m).condition_vector_size)
        if sizes[m] <= 0:
            raise UniactInputError(f"--condition-vector {m}: the {m} plugin gives no condition vector")
    return sizes


def slots(vocab: UnifiedVocabulary, modalities, ids: np.ndarray) -> list[tuple[str, int, np.ndarray]]:
    """``(modality, position of its closing delimiter, its local codes)`` for each of ``modalities``
    whose delimited condition is in ``ids`` (global ids)."""
    ids = np.asarray(ids)
    found = []
    for m in modalities:
        begins = np.flatnonzero(ids == vocab.special(begin_token(m)))
        ends = np.flatnonzero(ids == vocab.special(end_token(m)))
        if len(begins) and len(ends) and ends[0] > begins[0]:
            found.append((m, int(ends[0]), ids[begins[0] + 1 : ends[0]] - vocab.range_of(m).start))
    return found


def prompt_additions(generator, prompt: np.ndarray, length: int) -> torch.Tensor | None:
    """``[length, hidden]`` to add to the first ``length`` input embeddings of a prompt (global ids
    ``prompt`` first), or None when the generator has no condition vectors or the prompt none of them."""
    projectors = getattr(generator, "projectors", None)
    if projectors is None:
        return None
    found = slots(generator.vocab, projectors.sizes, prompt)
    if not found:
        return None
    add = torch.zeros(length, generator.spec.hidden_size)
    for m, position, codes in found:
        vector = torch.from_numpy(generator.vocab.tokenizer(m).condition_vectors([codes]))
        add[position] += projectors.maps[m](vector)[0].detach()
    return add


def add_to_embeddings(embeds: torch.Tensor, vectors: dict[str, dict[str, torch.Tensor]], projectors: ConditionProjectors) -> torch.Tensor:
    """A training batch's input embeddings ``[B, T, hidden]`` with each modality's projected vectors
    added at their slots (``vectors[m]``: ``batch``, ``position`` indices and ``vector`` rows)."""
    for m, v in vectors.items():
        projected = projectors.maps[m](v["vector"]).to(embeds.dtype)
        embeds = embeds.index_put((v["batch"], v["position"]), projected, accumulate=True)
    return embeds


class VectorTable:
    """Each distinct condition (by its codes) of the training examples → its vector, computed once
    per modality in one batch: examples keep ``(modality, position, row)``."""

    def __init__(self, vocab: UnifiedVocabulary, modalities: list[str], examples_ids: list[np.ndarray]):
        self.slots: list[list[tuple[str, int, int]]] = []
        keys: dict[str, dict[bytes, int]] = {m: {} for m in modalities}
        codes: dict[str, list[np.ndarray]] = {m: [] for m in modalities}
        for ids in examples_ids:
            row = []
            for m, position, local in slots(vocab, modalities, ids):
                key = local.astype(np.int64).tobytes()
                if key not in keys[m]:
                    keys[m][key] = len(codes[m])
                    codes[m].append(local)
                row.append((m, position, keys[m][key]))
            self.slots.append(row)
        self.vectors = {m: torch.from_numpy(vocab.tokenizer(m).condition_vectors(c)) if c else None for m, c in codes.items()}

    def item(self, i: int) -> list[tuple[str, int, torch.Tensor]]:
        """Example ``i``'s ``(modality, position, vector)`` slots."""
        return [(m, position, self.vectors[m][row]) for m, position, row in self.slots[i]]


def collate_vectors(items: list[list[tuple[str, int, torch.Tensor]]]) -> dict[str, dict[str, torch.Tensor]]:
    """A batch's ``vectors`` entry (see :func:`add_to_embeddings`) from its examples' slots."""
    out: dict[str, dict[str, list]] = {}
    for b, slots_of_example in enumerate(items):
        for m, position, vector in slots_of_example:
            entry = out.setdefault(m, {"batch": [], "position": [], "vector": []})
            entry["batch"].append(b)
            entry["position"].append(position)
            entry["vector"].append(vector)
    return {m: {"batch": torch.tensor(e["batch"]), "position": torch.tensor(e["position"]),
                "vector": torch.stack(e["vector"])} for m, e in out.items()}  # fmt: skip
