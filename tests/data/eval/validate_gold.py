#!/usr/bin/env python3
"""Check gold evaluation files (JSON Lines, format of shared/design/metrics.md).

usage: validate_gold.py [--taxonomy data/taxonomy.tsv] [--coverage] FILE.jsonl...

Checks every line: valid JSON object, unique ids (across all files given), required keys,
object names unique within a case, categories present in the taxonomy (first column; a
synonym is not accepted), counts (positive integer or ">=N"), attributes (color, material,
size in {big, small}), relations (vocabulary of metrics.md; a/b name objects of the case;
b present for binary relations, absent for against_wall/on_wall; quantifier "each" with
optional each_of "a"/"b"), commands (non-empty list of strings), absent (taxonomy
categories that no gold object's category equals or descends from).
Prints FILE:LINE: message for each problem and exits 1 if there was any.
With --coverage, prints a Markdown coverage table (relations, quantifiers, edit operations,
counts, attributes, scene types).
"""
import argparse
import collections
import json
import os
import re
import sys

BINARY = {"on", "under", "above", "inside", "next_to", "near", "left_of", "right_of",
          "in_front_of", "behind", "facing", "around"}
UNARY = {"against_wall", "on_wall"}
REL_ORDER = ["on", "under", "above", "inside", "next_to", "near", "left_of", "right_of",
             "in_front_of", "behind", "facing", "around", "against_wall", "on_wall"]
ATTR_KEYS = {"color", "material", "size"}
CASE_KEYS = {"id", "text", "scene_type", "objects", "relations", "commands", "absent", "source"}

# Edit verbs of docs/command_language.md (plus the editor's undo/redo meta-commands and
# attribute changes, which the docs say are rejected but people type).
OPS = [
    ("undo/redo", r"(undo|redo)"),
    ("attribute change (make X red)", r"(make|paint|turn) (the |it |them )?[\w' ]*?\b(red|blue|green|black|white|"
     r"yellow|gray|grey|brown|pink|purple|orange|wooden|leather|metal|glass)\b\s*$"),
    ("scale", r"(enlarge|grow|expand|scale|shrink|reduce|make (the |it |them )?[\w' ]*?(bigger|smaller|larger|"
     r"twice|half|\d+ times))"),
    ("select", r"(select|choose|pick|highlight)\b"),
    ("look_at", r"(look at|look|view|focus on|show|zoom in on)\b"),
    ("remove", r"(delete|remove|take away|take out|get rid of|erase)\b"),
    ("replace", r"(replace|swap|change|exchange)\b"),
    ("move (turn/rotate)", r"(turn|rotate)\b"),
    ("move", r"(move|shift|push|slide|drag|bring)\b|(put|place|set) (the|it|them|this|that|these)\b"),
    ("insert", r"(add|insert|include|hang)\b|(put|place|set) \w"),
]
FILLER = re.compile(r"^(please|now|then|can you|could you|and)\s+")
CLAUSE_SPLIT = re.compile(
    r"(?:\.\s+|\s+and\s+(?=(?:then\s+|now\s+)?(?:add|insert|include|put|place|set|remove|delete|take|get|"
    r"erase|replace|swap|change|exchange|move|shift|push|slide|drag|bring|turn|rotate|enlarge|shrink|"
    r"make|scale|select|choose|pick|highlight|look|view|focus|show|zoom|hang|undo|redo)\b))")


def load_taxonomy(path):
    parent = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            cols = line.rstrip("\n").split("\t")
            parent[cols[0].strip()] = cols[1].strip() if len(cols) > 1 else ""
    return parent


def ancestors(cat, parent):
    out = []
    while cat in parent and parent[cat]:
        cat = parent[cat]
        out.append(cat)
    return out


def classify(command):
    """Edit operations of one command string (several clauses may be joined)."""
    ops = []
    for clause in CLAUSE_SPLIT.split(command.strip().lower()):
        clause = clause.strip(" .!?,")
        while True:
            c2 = FILLER.sub("", clause)
            if c2 == clause:
                break
            clause = c2
        clause = re.sub(r"\s+please$", "", clause)
        if not clause:
            continue
        for name, pat in OPS:
            if re.match(pat, clause):
                ops.append(name)
                break
        else:
            ops.append("unclassified")
    return ops


def check_count(c):
    if isinstance(c, bool):
        return False
    if isinstance(c, int):
        return c >= 1
    if isinstance(c, str):
        m = re.fullmatch(r">=(\d+)", c)
        return bool(m) and int(m.group(1)) >= 1
    return False


def validate(paths, taxonomy):
    problems = []
    cases = []
    seen = {}

    def bad(where, msg):
        problems.append(f"{where}: {msg}")

    for path in paths:
        with open(path, encoding="utf-8") as f:
            lines = f.readlines()
        for ln, raw in enumerate(lines, 1):
            where = f"{path}:{ln}"
            if not raw.strip():
                bad(where, "empty line")
                continue
            try:
                case = json.loads(raw)
            except json.JSONDecodeError as e:
                bad(where, f"not JSON: {e}")
                continue
            if not isinstance(case, dict):
                bad(where, "not a JSON object")
                continue
            cases.append((where, case))
            for k in case:
                if k not in CASE_KEYS:
                    bad(where, f"unknown key {k!r}")
            cid = case.get("id")
            if not isinstance(cid, str) or not cid:
                bad(where, "missing id")
            elif cid in seen:
                bad(where, f"duplicate id {cid!r} (first at {seen[cid]})")
            else:
                seen[cid] = where
            if not isinstance(case.get("text"), str) or not case["text"].strip():
                bad(where, "missing text")
            if "scene_type" in case and not isinstance(case["scene_type"], str):
                bad(where, "scene_type must be a string")
            objs = case.get("objects")
            names = {}
            if not isinstance(objs, list) or not objs:
                bad(where, "objects must be a non-empty list")
                objs = []
            for o in objs:
                if not isinstance(o, dict):
                    bad(where, f"object is not an object: {o!r}")
                    continue
                n = o.get("name")
                if not isinstance(n, str) or not n:
                    bad(where, f"object without name: {o!r}")
                    continue
                if n in names:
                    bad(where, f"object name {n!r} used twice")
                names[n] = o
                for k in o:
                    if k not in {"name", "category", "count", "attributes"}:
                        bad(where, f"object {n!r}: unknown key {k!r}")
                cat = o.get("category")
                if cat not in taxonomy:
                    bad(where, f"object {n!r}: category {cat!r} not in taxonomy")
                if not check_count(o.get("count")):
                    bad(where, f"object {n!r}: bad count {o.get('count')!r}")
                attrs = o.get("attributes")
                if attrs is not None:
                    if not isinstance(attrs, dict) or not attrs:
                        bad(where, f"object {n!r}: attributes must be a non-empty object")
                    else:
                        for k, v in attrs.items():
                            if k not in ATTR_KEYS:
                                bad(where, f"object {n!r}: attribute {k!r} not color/material/size")
                            elif not isinstance(v, str) or not v:
                                bad(where, f"object {n!r}: attribute {k!r} must be a word")
                            elif k == "size" and v not in ("big", "small"):
                                bad(where, f"object {n!r}: size {v!r} not big/small")
            rels = case.get("relations")
            if not isinstance(rels, list):
                bad(where, "relations must be a list")
                rels = []
            keys_seen = set()
            for r in rels:
                if not isinstance(r, dict):
                    bad(where, f"relation is not an object: {r!r}")
                    continue
                rel = r.get("rel")
                for k in r:
                    if k not in {"rel", "a", "b", "quantifier", "each_of"}:
                        bad(where, f"relation {r!r}: unknown key {k!r}")
                if rel not in BINARY and rel not in UNARY:
                    bad(where, f"unknown relation {rel!r}")
                    continue
                if r.get("a") not in names:
                    bad(where, f"{rel}: a={r.get('a')!r} is not an object of the case")
                if rel in BINARY:
                    if r.get("b") not in names:
                        bad(where, f"{rel}: b={r.get('b')!r} is not an object of the case")
                    elif r.get("b") == r.get("a"):
                        bad(where, f"{rel}: a and b are the same object")
                elif "b" in r:
                    bad(where, f"{rel} takes no b")
                if "quantifier" in r and r["quantifier"] != "each":
                    bad(where, f"{rel}: quantifier {r['quantifier']!r} is not 'each'")
                if "each_of" in r:
                    if r.get("quantifier") != "each":
                        bad(where, f"{rel}: each_of without quantifier 'each'")
                    if r["each_of"] not in ("a", "b") or (r["each_of"] == "b" and rel in UNARY):
                        bad(where, f"{rel}: bad each_of {r['each_of']!r}")
                if rel == "around" and r.get("a") in names:
                    c = names[r["a"]].get("count")
                    if isinstance(c, int) and c < 2:
                        bad(where, "around needs a with count >= 2")
                key = json.dumps(r, sort_keys=True)
                if key in keys_seen:
                    bad(where, f"relation repeated: {r!r}")
                keys_seen.add(key)
            if "commands" in case:
                cmds = case["commands"]
                if not isinstance(cmds, list) or not cmds or not all(isinstance(c, str) and c.strip() for c in cmds):
                    bad(where, "commands must be a non-empty list of strings")
            if "absent" in case:
                ab = case["absent"]
                if "commands" not in case:
                    bad(where, "absent without commands")
                if not isinstance(ab, list) or not ab:
                    bad(where, "absent must be a non-empty list")
                    ab = []
                gold_cats = {o.get("category") for o in names.values()}
                for a in ab:
                    if a not in taxonomy:
                        bad(where, f"absent category {a!r} not in taxonomy")
                        continue
                    for gc in gold_cats:
                        if gc == a or a in ancestors(gc, taxonomy):
                            bad(where, f"absent {a!r} contradicts gold object category {gc!r}")
    return problems, cases


NUMBER_WORDS = ["one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven",
                "twelve"]
# Misspellings deliberately used in the gold texts and commands.
TYPOS = ["tabel", "chiar", "chiars", "bookshef", "sofaa", "moniter", "keybaord", "wardobe", "nighstands",
         "toliet", "televison", "refridgerator", "pilows", "armchiar", "cofee"]
IMPERATIVE = re.compile(r"^(put|place|hang|set|add|give me|make me|i want|i'd like|i need|for the .* i'd like)\b",
                        re.I)


def text_features(cases):
    f = collections.Counter()
    for _, c in cases:
        t = c["text"]
        low = t.lower()
        words = re.findall(r"[a-z']+|\d+", low)
        for w in NUMBER_WORDS:
            if w in words:
                f[f"number word '{w}'"] += 1
        if any(re.fullmatch(r"\d+", w) for w in words):
            f["count written in digits"] += 1
        if "a pair of" in low:
            f["'a pair of'"] += 1
        for w in ("several", "some", "a few", "full of", "pile of"):
            if re.search(r"\b" + w + r"\b", low):
                f[f"vague amount '{w}'"] += 1
        if re.search(r"\b(each|both)\b", low):
            f["'each' / 'both' in text"] += 1
        if IMPERATIVE.match(t.strip()) or re.search(r"\.\s+(put|place|hang)\b", t, re.I):
            f["imperative description"] += 1
        if t == low and not t.rstrip().endswith((".", "!", "?")):
            f["lowercase, no final punctuation"] += 1
        if "  " in t:
            f["extra spaces"] += 1
        if any(w in TYPOS for w in words) or any(w in TYPOS for cmd in c.get("commands", [])
                                                  for w in re.findall(r"[a-z]+", cmd.lower())):
            f["deliberate typo"] += 1
        if len(t.split()) >= 40:
            f["long list (>= 40 words)"] += 1
        if len(re.findall(r"\bwith\b", low)) >= 2:
            f["two or more 'with'"] += 1
        if len([x for x in re.split(r"[.!?]\s+", t.strip()) if x]) >= 2 and re.search(
                r"\b(it|them|the \w+)\b", t.split(".", 1)[1] if "." in t.rstrip(".") else ""):
            f["reference across sentences"] += 1
        objs = c.get("objects", [])
        if objs and all(isinstance(o.get("count"), str) for o in objs) and not c.get("relations"):
            f["room type only (all counts '>=N')"] += 1
    return sorted(f.items(), key=lambda x: x[0])


def coverage(cases):
    rel = collections.Counter()
    rel_each = collections.Counter()
    ops = collections.Counter()
    counts = collections.Counter()
    attrs = collections.Counter()
    scenes = collections.Counter()
    n_edit = n_absent = n_cmd = 0
    for _, c in cases:
        for r in c.get("relations", []):
            rel[r["rel"]] += 1
            if r.get("quantifier") == "each":
                rel_each[r["rel"]] += 1
        for o in c.get("objects", []):
            counts[str(o["count"])] += 1
            for k, v in (o.get("attributes") or {}).items():
                attrs[f"{k}={v}"] += 1
        scenes[c.get("scene_type", "(none)")] += 1
        if "commands" in c:
            n_edit += 1
            for cmd in c["commands"]:
                n_cmd += 1
                for op in classify(cmd):
                    ops[op] += 1
        n_absent += len(c.get("absent", []))
    out = []
    out.append(f"cases: {len(cases)} ({len(cases) - n_edit} descriptions, {n_edit} edit cases "
               f"with {n_cmd} commands, {n_absent} absent categories)\n")
    out.append("| relation | gold relations | with quantifier each |")
    out.append("|---|---|---|")
    for r in REL_ORDER:
        out.append(f"| {r} | {rel[r]} | {rel_each[r]} |")
    out.append(f"| total | {sum(rel.values())} | {sum(rel_each.values())} |\n")
    out.append("| edit operation | clauses |")
    out.append("|---|---|")
    for name, _ in sorted(OPS, key=lambda x: x[0]):
        out.append(f"| {name} | {ops[name]} |")
    if ops["unclassified"]:
        out.append(f"| unclassified | {ops['unclassified']} |")
    out.append("")

    def ckey(k):
        return (1, int(k[2:])) if k.startswith(">=") else (0, int(k))
    out.append("| count | gold objects |")
    out.append("|---|---|")
    for k in sorted(counts, key=ckey):
        out.append(f"| {k} | {counts[k]} |")
    out.append("")
    out.append("| attribute | gold objects |")
    out.append("|---|---|")
    for k in sorted(attrs):
        out.append(f"| {k} | {attrs[k]} |")
    out.append("")
    out.append("| text feature | cases |")
    out.append("|---|---|")
    for k, v in text_features(cases):
        out.append(f"| {k} | {v} |")
    out.append("")
    out.append("| scene_type | cases |")
    out.append("|---|---|")
    for k, v in sorted(scenes.items(), key=lambda x: (-x[1], x[0])):
        out.append(f"| {k} | {v} |")
    return "\n".join(out)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default_tax = os.path.normpath(os.path.join(here, "..", "..", "..", "data", "taxonomy.tsv"))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--taxonomy", default=default_tax)
    ap.add_argument("--coverage", action="store_true", help="print a Markdown coverage table")
    args = ap.parse_args()
    try:
        taxonomy = load_taxonomy(args.taxonomy)
    except OSError as e:
        print(f"{args.taxonomy}: cannot read taxonomy: {e}", file=sys.stderr)
        return 2
    try:
        problems, cases = validate(args.files, taxonomy)
    except OSError as e:
        print(f"cannot read: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    if args.coverage:
        print(coverage(cases))
    print(f"{len(cases)} cases, {len(problems)} problems", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
