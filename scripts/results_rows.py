"""Reads a hipbot results folder as `hipbot report` does (experiments/results_store.h).

Every line that is a row counts (any JSON spacing, CRLF, blank lines skipped; a line that is not a
row is skipped, as the report lists it); the row that stands for a key is its first ok row, else
its last error row. meta.json's history names the commits and machines; folders written before
the history have one flat entry, read the same way."""
import json
import os


def standing_rows(folder):
    """The rows of folder/results.jsonl, one per key, in order of first appearance."""
    by_key, order = {}, []
    with open(os.path.join(folder, "results.jsonl"), newline="") as f:
        for line in f.read().split("\n"):
            try:
                row = json.loads(line)
            except ValueError:
                continue  # blank, a torn fragment, or not JSON
            if not isinstance(row, dict) or not isinstance(row.get("key"), str):
                continue
            key = row["key"]
            if key not in by_key:
                order.append(key)
                by_key[key] = row
            elif by_key[key].get("status") != "ok":
                by_key[key] = row
    return [by_key[k] for k in order]


def history(folder):
    """meta.json's invocations, oldest first (commit, machine, started, ...)."""
    with open(os.path.join(folder, "meta.json")) as f:
        meta = json.load(f)
    if "history" in meta:
        return meta["history"]
    return [{"commit": meta.get("git_commit"), "machine": meta.get("machine", {})}]
