#!/usr/bin/env python3
"""Compares two CLI snapshots (scripts/cli-snapshot.sh) of two builds.

Every file must be byte-identical except for the report's fields that a
change of report format adds, which are named with --added (top-level keys of
a report, e.g. `methods`) and, with --typed-warnings, warnings that became
objects: `{"code", "message", "mode_index", "density_ped_m2"}` in the new
snapshot against the old snapshot's plain strings, compared by message with the
old mode numbers (from 0) read as the new ones (from 1). Prints one line per
file that differs otherwise and exits 1 if any does.

    scripts/snapshot-compare.py OLD_DIR NEW_DIR [--added methods] [--typed-warnings]
"""
import json
import re
import sys
from pathlib import Path


def renumber(message):
    return re.sub(r"\bMode (\d+)\b", lambda m: f"Mode {int(m.group(1)) + 1}", message)


def normalise(value, typed, old):
    """The value with warnings as sets of messages (old: renumbered)."""
    if isinstance(value, dict):
        out = {}
        for key, item in value.items():
            if typed and key == "warnings" and isinstance(item, list):
                messages = [w["message"] if isinstance(w, dict) else w for w in item]
                if old:
                    messages = [renumber(m) for m in messages]
                out[key] = sorted(set(messages))
            else:
                out[key] = normalise(item, typed, old)
        return out
    if isinstance(value, list):
        return [normalise(v, typed, old) for v in value]
    return value


def main():
    args = sys.argv[1:]
    typed = "--typed-warnings" in args
    added = [args[i + 1] for i, a in enumerate(args) if a == "--added"]
    old_dir, new_dir = [Path(a) for a in args if not a.startswith("--") and a not in added][:2]
    differing = 0
    for old in sorted(old_dir.iterdir()):
        new = new_dir / old.name
        if not new.exists():
            print(f"missing in {new_dir}: {old.name}")
            differing += 1
            continue
        a, b = old.read_bytes(), new.read_bytes()
        if a == b:
            continue
        try:
            va, vb = json.loads(a), json.loads(b)
        except json.JSONDecodeError:
            print(f"differs (not JSON): {old.name}")
            differing += 1
            continue
        for key in added:
            if isinstance(vb, dict):
                vb.pop(key, None)
        if normalise(va, typed, True) != normalise(vb, typed, False):
            print(f"differs: {old.name}")
            differing += 1
    print(f"{differing} files differ beyond the named changes")
    sys.exit(1 if differing else 0)


main()
