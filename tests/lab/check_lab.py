#!/usr/bin/env python3
"""Lab-level proof for one lab, from its lab.toml:

  reference    the reference scores max_score on every check, gets no diagnosis, and every uniform
               an exercise's program reads is varied by a check of that exercise (blind spots)
  template     the templates run, lose points on EVERY check, fail every fixed view, and get no wrong diagnosis
  equivalents  every rewrite in tests/equivalents/<lab>/ keeps full points and gets no diagnosis;
               per check, the rewrite closest to the threshold and the share of the allowance it
               uses are printed (tests/lab/allowance.py)
  cover        the fewest mistakes that list every check: each check (whole programs too) loses points
  mistakes[:EXERCISE]  every [[mistakes]] entry (of EXERCISE) loses points on each check it lists
               (default: every check of its exercise), every failing check names it ("looks like")
               and no other, and every check of the exercise loses points for at least one mistake
  NAME         one mistake, as above

Each mode writes WORKDIR/summary.json (per check: worst metrics) for tests/lab/thresholds_table.py.

usage: check_lab.py SHADELAB REPO_ROOT LAB WORKDIR MODE
"""
import json, shutil, subprocess, sys, tomllib
from pathlib import Path
from allowance import allowance_used

shadelab, root, lab, work, what = sys.argv[1], Path(sys.argv[2]), sys.argv[3], Path(sys.argv[4]), sys.argv[5]
work.mkdir(parents=True, exist_ok=True)
cache = work.parent / "cache"   # shared by the lab's tests (stores are atomic): references render once
failures = []
lab_toml = tomllib.loads((root / "labs" / lab / "lab.toml").read_text())
exercise_file = {e["name"]: e["file"] for e in lab_toml["exercises"]}
checks_spec = {c["name"]: c for c in lab_toml["checks"]}
mistakes = {m["name"]: m for m in lab_toml.get("mistakes", [])}
summary_out = {}

# Harness uniforms the lab cannot vary by name (the camera and the light vary by view).
HARNESS_UNIFORMS = {"u_model", "u_view", "u_projection", "u_normal_matrix", "u_eye_world", "u_eye_object",
                    "u_light_world", "u_light_object", "u_light_color", "u_resolution"}


def grade(submission: Path, name: str, extra=()) -> dict:
    out = work / f"{name}.json"
    cmd = [shadelab, "grade", "--root", str(root), "--lab", lab, "--submission", str(submission),
           "--cache", str(cache), "--json", str(out), "--quiet", "--hints", "diagnosis", *extra]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        print(proc.stdout, proc.stderr)
        sys.exit(f"FAIL: grade of {name} exited {proc.returncode}")
    return json.loads(out.read_text())["labs"][0]


def overlay(files: list, name: str) -> Path:
    """A submission made of the reference with `files` copied over it."""
    sub = work / "submissions" / name
    shutil.rmtree(sub, ignore_errors=True)
    shutil.copytree(root / "reference" / lab, sub / lab)
    for f in files:
        shutil.copy(f, sub / lab / f.name)
    return sub


def checks_of(result: dict) -> dict:
    return {c["name"]: c for c in result["checks"]}


def worst(c: dict) -> dict:
    metrics = [v["metrics"] for v in c["views"] if v.get("metrics")]
    if not metrics:
        return {}
    if "ssim" in metrics[0]:
        # PSNR of equal images is infinite: null in the grade JSON.
        psnr = min(float("inf") if m.get("psnr") is None else m["psnr"] for m in metrics)
        return {"ssim": min(m["ssim"] for m in metrics), "psnr": psnr}
    # A view with NaN has no max |error| (null in the grade JSON): the worst there is.
    out = {"max_abs": max(float("inf") if m.get("max_abs") is None else m["max_abs"] for m in metrics)}
    if all(m.get("over_tolerance") is not None for m in metrics):
        out["over_tolerance"] = max(m["over_tolerance"] for m in metrics)
    return out


def summary(c: dict) -> str:
    w = worst(c)
    text = ", ".join(f"{k} {v:.4g}" for k, v in w.items())
    d = c.get("diagnosis")
    return (f"{c['name']}: {c['status']} {c['points']:.2f}/{c['max_points']:.2f} {text}"
            + (f" [looks like {d['mistake']}]" if d else ""))


def record(kind: str, name: str, c: dict):
    summary_out.setdefault(kind, {}).setdefault(c["name"], {})[name] = {
        "points": c["points"], "max_points": c["max_points"], "worst": worst(c),
        "diagnosis": (c.get("diagnosis") or {}).get("mistake")}


def mistake_targets(m: dict) -> list:
    return m.get("checks") or [n for n, c in checks_spec.items() if c["exercise"] == m["exercise"]]


def varied_uniforms(check: dict) -> set:
    """Uniforms a check gives at least two values: across its views' params and its parameter
    sets (a uniform a set leaves out keeps its default), or drawn from a [random_views] range;
    a stress check's are the uniforms its [[stress]] sweeps."""
    if check.get("compare") == "stress":
        stress = next(s for s in lab_toml.get("stress", []) if s["name"] == check["stress"])
        return {i["name"] for i in stress["inputs"] if i["kind"] == "uniform" and len(set(i["values"])) > 1}
    defaults = {"u_time": 0.0, **lab_toml.get("uniforms", {})}
    values = {}
    for v in check.get("views", []) or [None]:
        view_params = lab_toml["views"][v].get("params", {}) if v else {}
        for p in check.get("params", [{}]):
            merged = {**view_params, **p}
            for k in set(defaults) | set(merged):
                values.setdefault(k, set()).add(json.dumps(merged.get(k, defaults.get(k))))
    out = {k for k, vs in values.items() if len(vs) > 1}
    if check.get("random_views", 0) > 0:
        out |= set(lab_toml.get("random_views", {}).get("params", {}))
        out |= set(lab_toml.get("random_views", {}).get("seeds", []))
    return out


if what == "reference":
    result = grade(root / "reference", "reference")
    for c in result["checks"]:
        print(summary(c))
        record("reference", "reference", c)
        if c["status"] != "pass" or abs(c["points"] - c["max_points"]) > 1e-9:
            failures.append(f"reference {c['name']}: {c['status']} {c['message']}")
        if c.get("diagnosis"):
            failures.append(f"reference {c['name']} must get no diagnosis, got {c['diagnosis']['mistake']}")
    if result["score"] < result["max_score"]:
        failures.append(f"reference scores {result['score']} < {result['max_score']}")
    # Blind spots: a uniform an exercise's program reads must be varied by a check of that exercise,
    # or a function that hard-codes its default value passes.
    read, varied = {}, {}
    for c in result["checks"]:
        spec = checks_spec[c["name"]]
        uniforms = set(c.get("uniforms_read", [])) - HARNESS_UNIFORMS
        read.setdefault(spec["exercise"], set()).update(uniforms)
        varied.setdefault(spec["exercise"], set()).update(varied_uniforms(spec))
    for exercise, names in sorted(read.items()):
        if exercise == "all":
            continue
        missing = sorted(names - varied[exercise])
        print(f"exercise {exercise}: reads {sorted(names)}; varied {sorted(names & varied[exercise])}")
        if missing:
            failures.append(f"exercise {exercise}: its programs read {missing}, which no check of it varies "
                            f"(add a params set or a [random_views] range)")
    # Every whole-program check is the target of at least one known mistake (the mistakes test proves it).
    for n, c in checks_spec.items():
        if not any(n in mistake_targets(m) for m in mistakes.values()):
            failures.append(f"check {n}: no [[mistakes]] entry lists it, so nothing proves it can fail")

elif what == "template":
    result = grade(root / "student", "template")
    for c in result["checks"]:
        print(summary(c))
        record("template", "template", c)
        if c["status"] in ("timeout", "crash"):
            failures.append(f"template {c['name']} must run, got {c['status']}")
        if c["diagnostics"]:
            failures.append(f"template {c['name']} must compile: {c['diagnostics'][0]['text']}")
        if not c["points"] < c["max_points"] - 1e-9:
            failures.append(f"template must lose points on {c['name']}, got {c['points']}/{c['max_points']}")
        if c.get("diagnosis"):
            failures.append(f"template {c['name']} is no known mistake, got 'looks like {c['diagnosis']['mistake']}'")
        # A fixed view where doing nothing is right pays the template: it tests nothing of the exercise.
        # (Not for stress checks: their views are input values, and "stays finite and bounded" holds
        # for a template at the harmless ones by design.)
        free = [v["name"] for v in c["views"] if v["status"] in ("pass", "warn") and not v["name"].startswith("random")]
        if free and checks_spec[c["name"]].get("compare") != "stress":
            failures.append(f"template passes fixed views of {c['name']}: {free} (choose views where the exercise shows)")
    if not result["score"] < 0.5 * result["max_score"]:
        failures.append(f"templates must score clearly less than the maximum: {result['score']} / {result['max_score']}")

elif what == "equivalents":
    for edir in sorted(p for p in (root / "tests" / "equivalents" / lab).iterdir() if p.is_dir()):
        files = sorted(edir.glob("*.glsl"))
        for f in files:
            if (root / "reference" / lab / f.name).read_bytes() == f.read_bytes():
                failures.append(f"equivalent {edir.name}/{f.name} is a byte copy of the reference: it proves nothing")
        result = grade(overlay(files, "equivalent_" + edir.name), "equivalent_" + edir.name)
        print(f"-- {edir.name}: {[f.name for f in files]}")
        for c in result["checks"]:
            print("   " + summary(c))
            record("equivalents", edir.name, c)
            if abs(c["points"] - c["max_points"]) > 1e-9:
                failures.append(f"equivalent {edir.name} must keep full points on {c['name']}: {c['message']}")
            if c.get("diagnosis"):
                failures.append(f"equivalent {edir.name} {c['name']} must get no diagnosis")
    # Per check, the correct writing that lands closest to the threshold: what the thresholds are
    # proven against (labs/<lab>/README.md, "Thresholds, justified per check").
    print("-- closest to the threshold, per check (share of the pass allowance used; 100% = on it)")
    for name, rows in summary_out.get("equivalents", {}).items():
        used = {n: allowance_used(checks_spec[name], r["worst"]) for n, r in rows.items()}
        used = {n: u for n, u in used.items() if u is not None}
        if not used:
            continue
        closest = max(used, key=used.get)
        w = ", ".join(f"{k} {v:.4g}" for k, v in rows[closest]["worst"].items())
        print(f"   {name}: {closest} uses {used[closest]:.1%} ({w}; require {checks_spec[name]['require']})")

else:
    if what == "cover":
        # The fewest mistakes that together list every check (the first in lab.toml order for each
        # check not yet covered): the fast proof that every check can fail and names its mistake.
        names, covered = [], set()
        for n, c in checks_spec.items():
            if n not in covered:
                m = next((m for m in mistakes.values() if n in mistake_targets(m)), None)
                if m and m["name"] not in names:
                    names.append(m["name"])
                    covered |= set(mistake_targets(m))
        exercise = ""
    elif what == "mistakes" or what.startswith("mistakes:"):
        exercise = what.partition(":")[2]
        names = [n for n, m in mistakes.items() if not exercise or m["exercise"] == exercise]
        if not names:
            sys.exit(f"FAIL: lab {lab} has no [[mistakes]] entry" + (f" for exercise {exercise}" if exercise else ""))
    else:
        names, exercise = [what], ""
    caught = set()
    for name in names:
        m = mistakes[name]
        targets = set(mistake_targets(m))
        unknown = targets - set(checks_spec)
        if unknown:
            failures.append(f"{name}: lists unknown checks {sorted(unknown)}")
        folder = root / "labs" / lab / "mistakes" / name
        files = sorted(folder.glob("*.glsl"))
        if [f.name for f in files] != [exercise_file[m["exercise"]]]:
            failures.append(f"{name}: {folder} must hold exactly {exercise_file[m['exercise']]}")
            continue
        # Only its exercise's checks and the whole programs can see it (isolation does the rest);
        # the checks it lists are graded (where it must lose points and be named).
        only = [a for t in sorted(targets) for a in ("--check", t)]
        checks = checks_of(grade(overlay(files, name), name, only))
        print(f"-- {name}")
        for cname, c in checks.items():
            print("   " + summary(c))
            record("mistakes", name, c)
            if c["points"] < c["max_points"] - 1e-9:
                caught.add(cname)
            if cname in targets and not c["points"] < c["max_points"] - 1e-9:
                failures.append(f"{name}: must lose points on {cname}, got {c['points']}/{c['max_points']}")
            got = (c.get("diagnosis") or {}).get("mistake")
            # A stress check is judged against double precision, never diagnosed.
            stress = checks_spec[cname].get("compare") == "stress"
            if stress and got:
                failures.append(f"{name}: stress check {cname} must get no diagnosis, got {got}")
            elif c["status"] == "fail" and got != name and not stress:
                failures.append(f"{name}: {cname} fails and must say 'looks like {name}', got {got or 'no diagnosis'}")
            if c["status"] != "fail" and got:
                failures.append(f"{name}: {cname} does not fail but names {got}")
    if what in ("mistakes", "cover") or exercise:
        for cname, c in checks_spec.items():
            if (not exercise or c["exercise"] == exercise) and (c["exercise"] != "all" or what == "cover") \
                    and cname not in caught:
                failures.append(f"check {cname}: no known mistake loses points on it")

(work / "summary.json").write_text(json.dumps(summary_out, indent=1))
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
