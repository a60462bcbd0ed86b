#!/usr/bin/env python3
"""Report tests: the VTK plot tool, the HTML pages in headless Chromium, the Xvfb/plot notes.

  check_report.py plot    --plot P --png-check C --work W
  check_report.py html    --shadelab S --png-check C --fixture F --work W
  check_report.py notes   --shadelab S --fixture F --work W
  check_report.py real    --shadelab S --png-check C --source S --work W [--mutant-of LAB/NAME]
  check_report.py layout  --shadelab S --work W          (class table in Chromium at 1280 and 1920 px)
  check_report.py quirks  --shadelab S --source S --work W  (class folders as they arrive; resume)
  check_report.py badges  --shadelab S --source S --work W  (timeout, crash, compile error cells)
  check_report.py reuse   --shadelab S --png-check C --source S --work W  (grade --json, then report)
Exit 0 = pass, 1 = fail, 77 = skipped (no chromium / Xvfb / plot tool).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77


class Failure(Exception):
    pass


def expect(condition, message):
    if not condition:
        raise Failure(message)


def skip(reason):
    print(f"SKIP: {reason}")
    sys.exit(SKIP)


def run(cmd, env=None, timeout=300, check=True):
    started = time.monotonic()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout)
    elapsed = time.monotonic() - started
    print(f"$ {' '.join(cmd)}  [{elapsed:.2f} s, rc {proc.returncode}]")
    if proc.stdout.strip():
        print(proc.stdout.rstrip())
    if proc.stderr.strip():
        print(proc.stderr.rstrip()[-3000:])
    if check and proc.returncode != 0:
        raise Failure(f"exit code {proc.returncode}: {' '.join(cmd)}")
    return proc


def env_without_display(**extra):
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.update(extra)
    return env


def chromium_path():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def chromium(url_path, *mode, window="1280,2000", fragment=""):
    """Runs headless Chromium on a local file with the flags that keep it offline and quiet."""
    browser = chromium_path()
    profile = tempfile.mkdtemp(prefix="shadelab-chromium-")
    try:
        cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--hide-scrollbars", f"--user-data-dir={profile}", "--virtual-time-budget=5000",
               f"--window-size={window}", *mode, "file://" + os.path.abspath(url_path) + fragment]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        return proc
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def dump_dom(page):
    for attempt in (1, 2):
        proc = chromium(page, "--dump-dom")
        # A loaded 2-core machine can starve Chromium's first start; one retry, said aloud.
        if proc.returncode == 0 and "data-images-total" in proc.stdout:
            return proc.stdout
        print(f"note: chromium attempt {attempt} on {page} gave rc {proc.returncode} without the load probe")
    expect(proc.returncode == 0 and "<body" in proc.stdout, f"chromium could not open {page}: {proc.stderr[-500:]}")
    return proc.stdout


def decoded_counts(dom):
    decoded = re.search(r'data-images-decoded="(\d+)"', dom)
    total = re.search(r'data-images-total="(\d+)"', dom)
    expect(decoded and total, "the page's load probe did not run (no data-images-decoded on <body>)")
    return int(decoded.group(1)), int(total.group(1))


def assert_self_contained(html, name):
    for src in re.findall(r'<img[^>]*\bsrc="([^"]*)"', html):
        expect(src.startswith("data:image/png;base64,"), f"{name}: an image is not embedded: {src[:80]}")
    expect("<link" not in html, f"{name}: links an external stylesheet")
    expect(not re.search(r'<script[^>]*\bsrc=', html), f"{name}: loads an external script")


def png_check(tool, png, *args):
    return run([tool, png, *args])


def expected_images(grade, with_plots=True):
    """Images a submission page must show: view triptychs, showcase steps, and its plots."""
    count = 0
    for lab in grade["labs"]:
        for check in lab["checks"]:
            views = check.get("views", [])
            # The page illustrates up to two non-passing views, or the first view when all pass.
            shown = [v for v in views if v.get("status", "skip") != "pass"][:2] or views[:1]
            for view in shown:
                count += len([k for k in ("submission", "reference", "heatmap") if view.get("images", {}).get(k)])
        for showcase in lab.get("showcases", []):
            count += len([s for s in showcase["steps"] if s.get("image")])
        if with_plots:
            count += len(lab.get("sweeps", [])) + (1 if lab["checks"] else 0)
    return count


# --------------------------------------------------------------------------------------------
def test_plot(args):
    if not os.path.exists(args.plot):
        skip("shadelab-plot was not built (SHADELAB_WITH_VTK off or VTK missing)")
    work = fresh(args.work)
    spec = {"title": "Error against view angle", "x_label": "view angle (degrees)", "y_label": "RMSE",
            "kind": "line", "log_y": True, "width": 640, "height": 400,
            "series": [{"name": "parallax (÷ z)", "x": [0, 40, 70, 85, 88], "y": [0.001, 0.004, 0.02, 0.1, 0.3]},
                       {"name": "offset limiting", "x": [0, 40, 70, 85, 88], "y": [0.001, 0.003, 0.008, 0.012, 0.0]}]}
    bars = {"title": "Points", "kind": "bar", "width": 300, "height": 200, "x_tick_labels": ["a", "b"],
            "series": [{"name": "earned", "x": [0, 1], "y": [1, 2]}]}
    histogram = {"title": "Scores", "kind": "histogram", "bins": 5, "width": 320, "height": 240,
                 "series": [{"name": "class", "y": [10, 20, 20, 55, 90, 100]}]}
    paths = {}
    for name, value in (("line", spec), ("bar", bars), ("histogram", histogram)):
        paths[name] = os.path.join(work, name + ".json")
        with open(paths[name], "w") as f:
            json.dump(value, f)
    bad = os.path.join(work, "bad.json")
    with open(bad, "w") as f:
        f.write('{"kind": "pie", "series": []}')
    cmd = [args.plot, paths["line"], os.path.join(work, "line.png"), bad, os.path.join(work, "bad.png"),
           paths["bar"], os.path.join(work, "bar.png"), paths["histogram"], os.path.join(work, "histogram.png")]
    if not os.environ.get("DISPLAY"):
        xvfb_run = shutil.which("xvfb-run")
        if not xvfb_run or not shutil.which("Xvfb"):
            skip("no DISPLAY and no Xvfb (apt-get install xvfb)")
        cmd = [xvfb_run, "-a", "-s", "-screen 0 1280x1024x24 -nolisten tcp"] + cmd
    started = time.monotonic()
    proc = run(cmd, check=False, timeout=120)
    print(f"plot time: {time.monotonic() - started:.2f} s for 3 plots (+1 bad spec), Xvfb start included")
    expect(proc.returncode == 1, f"a bad spec must make shadelab-plot exit 1, got {proc.returncode}")
    expect("bad.json" in proc.stderr and "pie" in proc.stderr, "the error must name the bad spec and its kind")
    expect(not os.path.exists(os.path.join(work, "bad.png")), "no PNG for a bad spec")
    png_check(args.png_check, os.path.join(work, "line.png"), "--width", "640", "--height", "400",
              "--min-stddev", "5", "--min-colours", "3")
    png_check(args.png_check, os.path.join(work, "bar.png"), "--width", "300", "--height", "200",
              "--min-stddev", "5", "--min-colours", "3")
    png_check(args.png_check, os.path.join(work, "histogram.png"), "--width", "320", "--height", "240",
              "--min-stddev", "5", "--min-colours", "3")
    # Without a display the tool refuses cleanly instead of segfaulting inside VTK.
    proc = run([args.plot, paths["line"], os.path.join(work, "nodisplay.png")], env=env_without_display(), check=False)
    expect(proc.returncode == 3 and "DISPLAY" in proc.stderr, "without DISPLAY: exit 3 and a message naming DISPLAY")


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def need_browser_and_x():
    if not chromium_path():
        skip("chromium is not installed (apt-get install chromium)")
    if not os.environ.get("DISPLAY") and not shutil.which("Xvfb"):
        skip("no DISPLAY and no Xvfb (apt-get install xvfb)")


def report(args, out, *inputs, env=None, check=True):
    cmd = [args.shadelab, "report", "--lang", "en", "-o", out]
    for grade_json in inputs:
        cmd += ["--grade-json", grade_json]
    started = time.monotonic()
    proc = run(cmd, env=env if env is not None else env_without_display(), check=check)
    return proc, time.monotonic() - started


def test_html(args):
    need_browser_and_x()
    work = fresh(args.work)
    bob = os.path.join(args.fixture, "bob", "grade.json")
    alice = os.path.join(args.fixture, "alice", "grade.json")
    with open(bob) as f:
        bob_grade = json.load(f)

    # One submission: index.html is its page.
    single = os.path.join(work, "single")
    proc, seconds = report(args, single, bob)
    print(f"report time (1 fixture submission, plots drawn): {seconds:.2f} s")
    if not os.environ.get("DISPLAY"):
        expect(re.search(r"started Xvfb on :\d+", proc.stdout), "the report must say it started Xvfb")
    index = os.path.join(single, "index.html")
    html = open(index, encoding="utf-8").read()
    print(f"HTML size (1 fixture submission): {len(html.encode()) / 1024:.0f} KiB")
    assert_self_contained(html, index)
    for section in ["summary", "lab-parallax", "lab-caillou", "showcases-parallax", "showcases-caillou",
                    "showcase-parallax-parallax_progression", "plots-parallax", "checks-parallax", "checks-caillou"] + \
            [f"check-{lab['lab']}-{c['name']}" for lab in bob_grade["labs"] for c in lab["checks"]]:
        expect(f'id="{section}"' in html, f"section #{section} is missing")
    for status in ("pass", "fail", "skip", "timeout", "crash"):
        expect(f'<span class="badge {status}">{status}</span>' in html, f"no {status} badge")
    expect("student/parallax/pom.glsl:7" in html, "the compile error's file:line is missing")
    expect(re.search(r'class="hit"><span class="ln">\s*7 \|</span>\s*float depth = layer_depht', html),
           "the excerpt must mark line 7 of the student's file")
    expect("Flat → normal mapping → parallax → offset limiting → POM" in html, "showcase title missing")
    for label in ("FLIP mean", "SSIM", "PSNR (dB)", "NaN count"):
        expect(f"<td>{label}</td>" in html, f"metrics table lacks {label}")
    expect("4096" in html, "the NaN count of the failing view is missing")

    dom = dump_dom(index)
    decoded, total = decoded_counts(dom)
    want = expected_images(bob_grade)
    print(f"images: {decoded} decoded of {total} (expected {want})")
    expect(total == want, f"{total} images on the page, expected {want}")
    expect(decoded == total, f"only {decoded} of {total} images decoded")

    # The page's own script: "compare" stacks the view's submission over its reference with a
    # slider, a click on a render shows it full size.
    dom = chromium(index, "--dump-dom", fragment="#compare-first").stdout
    found = re.search(r'<div class="compare"><div class="stack dark"><img src="data:image/png;base64,([^"]{40})[^"]*" '
                      r'alt="([^"]*)"><img [^>]*src="data:image/png;base64,([^"]{40})[^"]*" alt="([^"]*)"', dom)
    expect(found, "#compare-first did not open a comparison of two embedded images")
    expect("reference" in found.group(2) and "submission" in found.group(4),
           f"the comparison stacks {found.group(4)!r} over {found.group(2)!r}")
    expect('type="range"' in dom and 'class="flicker"' in dom, "the comparison lacks its slider or flicker switch")
    dom = chromium(index, "--dump-dom", fragment="#zoom-first").stdout
    expect(re.search(r'<div class="zoomed"><img src="data:image/png;base64,', dom),
           "#zoom-first did not show the render enlarged")

    shot = os.path.join(work, "single.png")
    proc = chromium(index, f"--screenshot={shot}")
    expect(os.path.exists(shot), f"no screenshot: {proc.stderr[-400:]}")
    png_check(args.png_check, shot, "--width", "1280", "--height", "2000", "--min-stddev", "20",
              "--min-colours", "200")

    # A class: index.html is the class page; each submission has its own self-contained page.
    klass = os.path.join(work, "class")
    proc, seconds = report(args, klass, alice, bob)
    print(f"report time (class of 2 fixture submissions): {seconds:.2f} s")
    index = os.path.join(klass, "index.html")
    html = open(index, encoding="utf-8").read()
    assert_self_contained(html, index)
    for section in ("class-table", "class-plots"):
        expect(f'id="{section}"' in html, f"class page lacks #{section}")
    for name in ("alice", "bob"):
        expect(f'href="submissions/{name}.html"' in html, f"class page does not link {name}")
        page = os.path.join(klass, "submissions", name + ".html")
        sub = open(page, encoding="utf-8").read()
        assert_self_contained(sub, page)
        expect('href="../index.html"' in sub, f"{name}'s page does not link back to the class page")
        assert_lean(sub, page)
        print(f"{page}: {len(sub.encode()) / 1024:.0f} KiB")
    expect('<td class="cell timeout"' in html and '<td class="cell pass"' in html, "score cells lack status colours")
    dom = dump_dom(index)
    decoded, total = decoded_counts(dom)
    expect(total == 2 and decoded == 2, f"class page: {decoded}/{total} plots decoded, expected 2/2")
    dom = dump_dom(os.path.join(klass, "submissions", "alice.html"))
    decoded, total = decoded_counts(dom)
    with open(alice) as f:
        want = expected_images(json.load(f))
    expect(total == want and decoded == total, f"alice's page: {decoded}/{total} decoded, expected {want}")


def test_notes(args):
    work = fresh(args.work)
    bob = os.path.join(args.fixture, "bob", "grade.json")
    with open(bob) as f:
        pictures = expected_images(json.load(f), with_plots=False)

    # No Xvfb on PATH and no DISPLAY: the page is written without plots and says how to fix it.
    out = os.path.join(work, "no-xvfb")
    empty_bin = fresh(os.path.join(work, "empty-bin"))
    proc, _ = report(args, out, bob, env=env_without_display(PATH=empty_bin))
    html = open(os.path.join(out, "index.html"), encoding="utf-8").read()
    expect("apt-get install xvfb" in proc.stdout, "the report must say how to install Xvfb")
    expect("apt-get install xvfb" in html and 'id="notes"' in html, "the page must carry the note")
    expect("plot not drawn" in html, "missing plots must be marked in the page")
    expect(html.count("<img") == pictures, f"{html.count('<img')} images, expected {pictures} (no plots)")

    # The plot tool crashes: the report is still written, with a note naming the signal.
    crasher = os.path.join(work, "crashing-plot")
    with open(crasher, "w") as f:
        f.write("#!/bin/sh\necho 'about to crash' >&2\nkill -SEGV $$\n")
    os.chmod(crasher, 0o755)
    out = os.path.join(work, "crash")
    if os.environ.get("DISPLAY") or shutil.which("Xvfb"):
        proc, _ = report(args, out, bob, env=env_without_display(SHADELAB_PLOT=crasher))
        html = open(os.path.join(out, "index.html"), encoding="utf-8").read()
        expect("signal 11" in proc.stdout and "signal 11" in html, "a crashing plotter must be reported with its signal")
        expect("about to crash" in html, "the note must quote the plotter's last words")
        expect(not re.search(r"Xvfb on :\d+.*\n.*Xvfb", proc.stdout), "Xvfb must be started once")

        # Plots already drawn from the same specs are reused: no Xvfb the second time.
        if os.path.exists(args.plot):
            out = os.path.join(work, "reuse")
            report(args, out, bob)
            proc, seconds = report(args, out, bob)
            expect("started Xvfb" not in proc.stdout, "a rerun with the same plots must not start Xvfb")
            expect("0/0 plots" not in proc.stdout, "the plots must still be counted")
            print(f"report time with cached plots: {seconds:.2f} s")
    else:
        print("note: no Xvfb here, the crash and reuse cases were not run")

    # Bad input is an InputError: exit 2 and the file named.
    proc = run([args.shadelab, "report", "-o", os.path.join(work, "bad"), "--grade-json",
                os.path.join(work, "missing.json")], check=False)
    expect(proc.returncode == 2 and "missing.json" in proc.stderr, "a missing grade.json must exit 2 naming it")


def make_mutant_submission(source, mutant_of, work):
    """A known-wrong submission: the reference's files for the lab with the mutant's files on top."""
    lab, name = mutant_of.split("/")
    folder = os.path.join(work, name)
    shutil.copytree(os.path.join(source, "reference", lab), os.path.join(folder, lab))
    mutant_dir = os.path.join(source, "labs", lab, "mistakes", name)
    for file in os.listdir(mutant_dir):
        if file.endswith(".glsl"):
            shutil.copy(os.path.join(mutant_dir, file), os.path.join(folder, lab, file))
    return lab, folder


def test_real(args):
    need_browser_and_x()
    work = fresh(args.work)
    out = os.path.join(work, "out")
    cmd = [args.shadelab, "report", "--lang", "en", "--root", args.source, "-o", out,
           "--submission", os.path.join(args.source, "student")]
    if args.mutant_of:
        lab, mutant = make_mutant_submission(args.source, args.mutant_of, work)
        cmd += ["--submission", mutant, "--lab", lab]
    started = time.monotonic()
    proc = run(cmd, env=env_without_display(), timeout=1200)
    print(f"report time (student{' + mutant' if args.mutant_of else ''}, graded): {time.monotonic() - started:.1f} s")
    started = time.monotonic()
    proc = run(cmd, env=env_without_display(), timeout=600)
    print(f"report time (same, cached grades and plots): {time.monotonic() - started:.1f} s")
    expect("reused the cached grade" in proc.stdout, "the second run must reuse the cached grades")
    expect("started Xvfb" not in proc.stdout, "the second run must reuse the plots")
    pages = [os.path.join(out, "index.html")]
    if args.mutant_of:
        pages += [os.path.join(out, "submissions", f) for f in sorted(os.listdir(os.path.join(out, "submissions")))]
    for page in pages:
        html = open(page, encoding="utf-8").read()
        assert_self_contained(html, page)
        print(f"{page}: {len(html.encode()) / 1024:.0f} KiB")
        assert_lean(html, page)
        if os.sep + "submissions" + os.sep in page:
            run_line = re.search(r'<div class="sub" id="run">([^<]*)</div>', html)
            expect(run_line is not None and re.search(r"(graded|noté le) 20\d\d-\d\d-\d\d \d\d:\d\d UTC", run_line.group(1)) and " · ? · " not in run_line.group(1),
                   f"{page}: no run metadata (shadelab version, GL renderer and version, date)")
        dom = dump_dom(page)
        decoded, total = decoded_counts(dom)
        expect(total > 0 and decoded == total, f"{page}: {decoded}/{total} images decoded")
        if page.endswith(os.path.basename(args.mutant_of or "-") + ".html"):
            expect('<span class="badge fail">fail</span>' in html, "the mutant's page must show a failing check")
    shot = os.path.join(work, "real.png")
    chromium(pages[-1], f"--screenshot={shot}")
    png_check(args.png_check, shot, "--width", "1280", "--height", "2000", "--min-stddev", "20", "--min-colours", "200")


# --------------------------------------------------------------------------------------------
PAGE_LIMIT = 2 * 1024 * 1024  # bytes per page: what a course site or a mail takes without fuss


def assert_lean(html, name):
    """At most PAGE_LIMIT bytes, no image embedded twice, every embedded PNG without alpha."""
    size = len(html.encode())
    expect(size <= PAGE_LIMIT, f"{name}: {size / 1048576:.2f} MB, over the 2 MB a page may weigh")
    uris = re.findall(r'src="data:image/png;base64,([^"]*)"', html)
    expect(len(uris) == len(set(uris)), f"{name}: {len(uris) - len(set(uris))} images embedded more than once")
    import base64 as b64
    for uri in uris:
        header = b64.b64decode(uri[:44])
        colour_type = header[25]
        # 4 and 6 carry alpha: a render must be composited over its background before it is saved.
        expect(colour_type not in (4, 6), f"{name}: an embedded PNG has an alpha channel (colour type {colour_type})")


def synthetic_grade(name, labs, pattern):
    """A grade result with many checks and no images: enough to lay the class table out."""
    result = {"schema": "shadelab.grade/2", "submission": f"/class/{name}", "seed": 1, "labs": []}
    score = max_score = 0
    for lab, count in labs:
        checks = []
        for i in range(count):
            status = pattern(lab, i)
            points = 2.0 if status == "pass" else 0.0
            check = {"name": "whole_program" if i == 0 else f"check_with_a_long_name_{i}", "exercise": "x",
                     "status": status, "points": points, "max_points": 2.0, "message": status, "diagnostics": []}
            if status == "compile":
                check["status"] = "fail"
                check["diagnostics"] = [{"file": f"{lab}/x.glsl", "line": 3, "severity": "error", "message": "syntax"}]
            checks.append(check)
            score += points
            max_score += 2.0
        result["labs"].append({"lab": lab, "title": f"The {lab} lab", "score": 0, "max_score": 0, "checks": checks})
    result["score"], result["max_score"] = score, max_score
    return result


def layout_of(page, width):
    for attempt in (1, 2):
        proc = chromium(page, "--dump-dom", window=f"{width},900")
        found = re.search(r'data-layout="([^"]*)"', proc.stdout)
        if found:
            import html as htmlmod
            return json.loads(htmlmod.unescape(found.group(1)))
        print(f"note: chromium attempt {attempt} gave no layout probe (rc {proc.returncode})")
    raise Failure(f"the class page's layout probe did not run at {width} px: {proc.stderr[-400:]}")


def test_layout(args):
    if not chromium_path():
        skip("chromium is not installed (apt-get install chromium)")
    work = fresh(args.work)
    labs = [("parallax", 12), ("bidon", 10), ("caillou", 12)]  # 34 checks: wider than any window
    statuses = ["pass", "fail", "timeout", "crash", "compile", "skip"]
    inputs = []
    for n, name in enumerate(["ana", "bruno", "chloe"]):
        # ana fails every 2nd check, bruno every 3rd, chloe every 4th: three different totals.
        grade = synthetic_grade(name, labs, lambda lab, i, n=n: "pass" if (i + 1) % (n + 2) else
                                statuses[1 + (i // (n + 2) + n) % 5])
        path = os.path.join(work, f"{name}.json")
        with open(path, "w") as f:
            json.dump(grade, f)
        inputs.append((name, grade["score"], path))
    out = os.path.join(work, "out")
    report(args, out, *[p for _, _, p in inputs])
    index = os.path.join(out, "index.html")
    html = open(index, encoding="utf-8").read()
    # Two header rows: each lab once, spanning its checks; each check name once per lab.
    for lab, count in labs:
        expect(re.search(rf'<th colspan="{count}" class="lab" title="{lab}"><span>The {lab} lab</span></th>', html),
               f"no header spanning the {count} checks of {lab}")
    header = html[html.index("<thead>"):html.index("</thead>")]
    expect(header.count(">whole_program</th>") == len(labs), "whole_program must head one column per lab")
    for width in (1280, 1920):
        layout = layout_of(index, width)
        print(f"{width} px: {layout}")
        left, right = layout["box"]
        expect(right - left <= width, f"{width} px: the table's box is wider than the window")
        for part in ("head", "cell"):
            a, b = layout[part]
            expect(left - 0.5 <= a and b <= right + 0.5 and b <= width,
                   f"{width} px: the total column's {part} is drawn at {a:.0f}..{b:.0f}, outside the visible "
                   f"{left:.0f}..{right:.0f}")
    # Sorting on the total: "#sort-total" clicks its header once (highest first).
    proc = chromium(index, "--dump-dom", window="1280,900")  # load once without the hash: warm profile
    sorted_page = os.path.join(out, "index.html")
    layout = None
    for attempt in (1, 2):
        browser = chromium_path()
        profile = tempfile.mkdtemp(prefix="shadelab-chromium-")
        proc = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", f"--user-data-dir={profile}",
                               "--virtual-time-budget=5000", "--dump-dom",
                               "file://" + os.path.abspath(sorted_page) + "#sort-total"],
                              capture_output=True, text=True, timeout=120)
        shutil.rmtree(profile, ignore_errors=True)
        found = re.search(r'data-layout="([^"]*)"', proc.stdout)
        if found:
            import html as htmlmod
            layout = json.loads(htmlmod.unescape(found.group(1)))
            break
    expect(layout, "no layout probe after sorting")
    want = [name for name, _, _ in sorted(inputs, key=lambda x: -x[1])]
    expect(want != [name for name, _, _ in inputs], "the fixture's totals must not already be in order")
    expect(layout["order"] == want, f"sorted on total: {layout['order']}, expected {want}")


def tiny_root_copy(source, work):
    root = os.path.join(source, "tests", "fixtures", "root")
    return root, os.path.join(root, "reference", "tiny")


def class_report(args, root, klass, out, *extra):
    cmd = [args.shadelab, "report", "--lang", "en", "--root", root, "--cache", os.path.join(args.work, "cache"), "--class", klass,
           "-o", out, "--no-plots", "--jobs", "2", *extra]
    return run(cmd, env=env_without_display(), check=False, timeout=600)


def class_rows(index):
    html = open(index, encoding="utf-8").read()
    return re.findall(r'<tr><td class="name" data-v="([^"]*)">', html), html


def test_quirks(args):
    work = fresh(args.work)
    root, reference = tiny_root_copy(args.source, work)
    klass = os.path.join(work, "class")
    def student(path):
        shutil.copytree(reference, os.path.join(klass, path, "tiny"))
    student("alice")
    student("__MACOSX/alice")                 # macOS zip metadata: never a student
    os.makedirs(os.path.join(klass, ".git", "objects"))
    with open(os.path.join(klass, ".DS_Store"), "wb") as f:
        f.write(b"\0\0\0\1Bud1")
    student("zoe_zip/zoe")                    # zipped folder: one level deeper
    os.makedirs(os.path.join(klass, "zoe_zip", "__MACOSX"))
    student("Bob")
    student("bob")                            # collides with Bob once case-folded
    os.makedirs(os.path.join(klass, "empty", "notes"))  # no lab folder at all
    out = os.path.join(work, "out")
    proc = class_report(args, root, klass, out)
    expect(proc.returncode == 0, f"report exited {proc.returncode}")
    rows, html = class_rows(os.path.join(out, "index.html"))
    expect(sorted(rows) == ["Bob", "alice", "bob-2", "zoe_zip"], f"class rows {rows}")
    for needle in ("__MACOSX", ".git", ".DS_Store", "nested one folder deeper", "zoe_zip/zoe", "collide",
                   "no lab folder"):
        expect(needle in proc.stderr, f"stderr lacks a warning mentioning {needle!r}")
        expect(needle in html[:html.index('id="class-table"')], f"the class page's notes lack {needle!r}")
    scores = dict(re.findall(r'data-v="([^"]*)"><a href[^>]*>[^<]*</a></td>.*?<td class="num total" data-v="([^"]*)"',
                             html))
    expect(scores.get("zoe_zip") == "2", f"zoe_zip (the reference, nested) must score 2/2, got {scores}")

    # A killed class run resumes: what a finished run left in data/ is reused, not graded again.
    alice_grade = os.path.join(out, "data", "alice", "grade.json")
    before = os.stat(alice_grade).st_mtime_ns
    student("carol")
    time.sleep(0.05)
    proc = class_report(args, root, klass, out)
    expect(proc.returncode == 0, f"second report exited {proc.returncode}")
    expect(re.search(r"reused the cached grade of .*class/alice\b", proc.stdout), "alice must be reused")
    expect(re.search(r"report: graded .*class/carol\b", proc.stdout), "carol must be graded")
    expect(os.stat(alice_grade).st_mtime_ns == before, "alice's grade.json was rewritten")
    rows, _ = class_rows(os.path.join(out, "index.html"))
    expect("carol" in rows and len(rows) == 5, f"rows after resuming: {rows}")


def test_badges(args):
    work = fresh(args.work)
    root, reference = tiny_root_copy(args.source, work)
    klass = os.path.join(work, "class")
    for name in ("endless_loop", "memory_hog", "syntax_error"):
        shutil.copytree(os.path.join(args.source, "tests", "fixtures", "submissions", name), os.path.join(klass, name))
    shutil.copytree(reference, os.path.join(klass, "reference_copy", "tiny"))
    out = os.path.join(work, "out")
    # The least --memory-mb accepted here (it grows with the core count): memory_hog dies of it.
    floor = re.search(r"at least (\d+)", run([args.shadelab, "grade", "--memory-mb", "1"], check=False).stderr).group(1)
    proc = class_report(args, root, klass, out, "--timeout", "20", "--memory-mb", floor)
    expect(proc.returncode == 0, f"report exited {proc.returncode}")
    html = open(os.path.join(out, "index.html"), encoding="utf-8").read()
    rows = dict(re.findall(r'<tr><td class="name" data-v="([^"]*)">(.*?)</tr>', html, re.S))
    expect(set(rows) == {"endless_loop", "memory_hog", "syntax_error", "reference_copy"}, f"rows {list(rows)}")
    for name, verdict in (("endless_loop", "timeout"), ("memory_hog", "crash"), ("syntax_error", "compile error")):
        expect(f'">{verdict}</span></td>' in rows[name], f"{name}'s cell must carry a {verdict!r} badge: {rows[name]}")
    expect("badge" not in rows["reference_copy"].split('class="num total"')[0], "a passing cell shows its points")


def test_reuse(args):
    """The README's first command: grade --json, then report the same grade without grading again."""
    if not chromium_path():
        skip("chromium is not installed (apt-get install chromium)")
    work = fresh(args.work)
    root = os.path.join(work, "root")  # a copy: the test edits a reference file below
    shutil.copytree(os.path.join(args.source, "tests", "fixtures", "root"), root,
                    ignore=shutil.ignore_patterns(".shadelab-cache"))
    results = os.path.join(work, "results")
    run([args.shadelab, "grade", "--root", root, "--cache", os.path.join(work, "cache"), "--submission",
         os.path.join(root, "reference"), "--json", os.path.join(results, "grade.json"), "--images", results,
         "--showcases", "--sweeps"])
    out = os.path.join(work, "out")
    proc = run([args.shadelab, "report", "--lang", "en", "--grade-json", os.path.join(results, "grade.json"), "-o", out, "--no-plots"],
               env=env_without_display())
    expect("reused the grade in" in proc.stdout and "not graded again" in proc.stdout,
           "report must say it reused the saved grade")
    expect("report: graded" not in proc.stdout, "report graded again")
    expect(not os.path.exists(os.path.join(out, "data", "reference")), "report wrote a grade of its own")
    index = os.path.join(out, "index.html")
    html = open(index, encoding="utf-8").read()
    decoded, total = decoded_counts(dump_dom(index))
    expect(total >= 3 and decoded == total, f"the reused grade's pictures: {decoded}/{total} decoded")
    assert_lean(html, index)
    # Once an input changed, the saved grade is stale: refused (exit 2, naming the file), never shown.
    with open(os.path.join(root, "reference", "tiny", "colour.glsl"), "a") as f:
        f.write("// edited after grading\n")
    proc = run([args.shadelab, "report", "--lang", "en", "--grade-json", os.path.join(results, "grade.json"), "-o",
                os.path.join(work, "stale"), "--no-plots"], env=env_without_display(), check=False)
    expect(proc.returncode == 2 and "made from other inputs" in proc.stdout + proc.stderr,
           f"a stale saved grade must be refused (exit {proc.returncode})")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("mode", choices=["plot", "html", "notes", "real", "layout", "quirks", "badges", "reuse"])
    parser.add_argument("--shadelab")
    parser.add_argument("--plot", default="")
    parser.add_argument("--png-check")
    parser.add_argument("--fixture")
    parser.add_argument("--source")
    parser.add_argument("--mutant-of", help="LAB/NAME under labs/LAB/mistakes")
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    try:
        {"plot": test_plot, "html": test_html, "notes": test_notes, "real": test_real, "layout": test_layout,
         "quirks": test_quirks, "badges": test_badges, "reuse": test_reuse}[args.mode](args)
    except Failure as failure:
        print(f"FAIL: {failure}")
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
