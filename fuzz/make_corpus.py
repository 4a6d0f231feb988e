#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpus into fuzz/corpus/: every deck the
tests hold as a raw string (R"(*KEYWORD ...)"), the small example decks,
and a few programs of C API calls for capi_fuzz (first byte odd). Run it
again when the tests' decks change; the files are committed. Inputs a fuzzer
found (found_*) are kept: each is a regression test the suite replays."""
import pathlib, re, struct

root = pathlib.Path(__file__).resolve().parent.parent
out = root / "fuzz" / "corpus"
out.mkdir(exist_ok=True)
for old in out.glob("*"):
    if not old.name.startswith("found_"):  # inputs a fuzzer found: kept, regression tests
        old.unlink()
n = 0


def literal_lines(block):
    """The string literals of a braced list of lines ("*KEYWORD", ...)."""
    return [bytes(m.group(1), "utf-8").decode("unicode_escape") for m in re.finditer(r'"((?:[^"\\]|\\.)*)"', block)]


for src in sorted((root / "tests").rglob("*.cpp")):
    text = src.read_text()
    decks = [m.group(1) for m in re.finditer(r'R"\((\*KEYWORD.*?)\)"', text, re.S)]
    for m in re.finditer(r'"\*KEYWORD",', text):
        end = text.find("}", m.start())
        decks.append("\n".join(literal_lines(text[m.start():end])) + "\n")
    for k, deck in enumerate(decks):
        if len(deck) <= 8192:
            (out / f"{src.stem}_{k}.k").write_text(deck)
            n += 1
for deck in sorted((root / "examples").rglob("*.k")):
    if deck.stat().st_size <= 8192:
        (out / deck.name).write_text(deck.read_text())
        n += 1
# Programs for capi_fuzz: opcode bytes and value-table indices (see Bytes::real).
D, E, PR, R, ONE, DT, G, HALF, ZERO = 7, 8, 5, 1, 3, 11, 10, 6, 0
programs = {
    "calls_two_spheres.bin": [1, 0, D, E, PR, 1, 0, 2, 2, ZERO, ZERO, R, ZERO, ZERO, 22, R, R, ZERO, ZERO, ZERO,
                              ZERO, ZERO, ZERO, 0, 0, 4, ONE, DT, 0, ZERO, ZERO, ZERO, G, 7, 8, 3],
    "calls_wall_domain.bin": [3, 0, D, E, PR, 1, 0, 5, ZERO, ZERO, ZERO, ZERO, ZERO, ONE, HALF, 6, 4, 4, 4, ONE,
                              ONE, ONE, 0, 1, 0, 2, 1, ZERO, ZERO, R, R, ZERO, 0, 7, 8, 3, 9, 1, 1, 2, ZERO],
    "calls_contact_pair.bin": [5, 0, D, E, PR, 1, 0, 1, 0, 3, 1, HALF, HALF, HALF, ZERO, 0, 0, 0, ZERO, ZERO,
                               ZERO, 12, 0, 1, 255, HALF, HALF, HALF, 7],
}
for name, prog in programs.items():
    (out / name).write_bytes(bytes(prog))
    n += 1
print(f"{n} seeds in {out.relative_to(root)}")
