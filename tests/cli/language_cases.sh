#!/usr/bin/env bash
# Student-facing text in the course's two languages (issue 10): --lang and [lab] lang pick the
# language of messages and diagnoses, machine-readable output stays the same, bad language tables
# are exit 2 at their line. Usage: language_cases.sh SHADELAB PROJECT_ROOT WORKDIR CASE
set -uo pipefail
shadelab=$1 project=$2 work=$3 case=$4
source "$(dirname "${BASH_SOURCE[0]}")/case_helpers.sh"
rm -rf "$work" && mkdir -p "$work"
fixtures=$project/tests/fixtures

# A bidon submission: the reference's files with one known mistake (the diffuse term not tinted).
make_mistake_submission() {
  mkdir -p "$work/sub/bidon"
  cp "$project"/reference/bidon/*.glsl "$work/sub/bidon/"
  cp "$project/labs/bidon/mistakes/phong_diffuse_untinted/phong_lighting.glsl" "$work/sub/bidon/"
}

case $case in
  known_mistake_fr_en)
    make_mistake_submission
    grade=("$shadelab" grade --root "$project" --submission "$work/sub" --lab bidon --check phong_label
           --cache "$work/cache" --quiet)
    # The lab's own language (bidon: [lab] lang = "fr").
    run "${grade[@]}" --json "$work/default.json"
    expect_rc 0
    expect_text "vues échouent"
    expect_text "Cela ressemble à : le terme diffus n'est pas multiplié par l'albédo : le côté éclairé devient gris"
    expect_text "Bidon : mélange de textures et Phong par matériau"
    expect_text "échec"
    if grep -qF "Looks like" <<<"$out"; then fail "French output holds English wording"; fi
    run "${grade[@]}" --lang fr --json "$work/fr.json"
    expect_rc 0
    expect_text "Cela ressemble à : le terme diffus n'est pas multiplié par l'albédo"
    run "${grade[@]}" --lang en --json "$work/en.json"
    expect_rc 0
    expect_text "views fail"
    expect_text "Looks like: the diffuse term is not multiplied by the albedo: the lit side turns grey"
    expect_text "Bidon: texture blending and Phong per material"
    if grep -qF "Cela ressemble" <<<"$out"; then fail "English output holds French wording"; fi
    # Machine-readable output does not change with the language: keys, statuses, points, the
    # diagnosed mistake; only the messages (and the lab title, student-facing) differ.
    python3 - "$work/fr.json" "$work/en.json" "$work/default.json" <<'PY' || fail "JSON across languages"
import json, sys
fr, en, default = (json.load(open(p)) for p in sys.argv[1:])
cf, ce = fr["labs"][0]["checks"][0], en["labs"][0]["checks"][0]
assert fr["schema"] == en["schema"] == "shadelab.grade/2"
assert cf["status"] == ce["status"] == "fail", (cf["status"], ce["status"])
assert cf["points"] == ce["points"] and cf["diagnosis"]["mistake"] == ce["diagnosis"]["mistake"] == "phong_diffuse_untinted"
# (uniforms_read comes with a fresh render only: the second grade reuses the first's renders.)
keys = lambda c: sorted(set(c) - {"uniforms_read"})
assert keys(cf) == keys(ce), (keys(cf), keys(ce))
assert "vues échouent" in cf["message"] and "views fail" in ce["message"], (cf["message"], ce["message"])
assert cf["diagnosis"]["text"].startswith("le terme diffus"), cf["diagnosis"]
assert ce["diagnosis"]["text"].startswith("the diffuse term"), ce["diagnosis"]
assert default["labs"][0]["checks"][0]["message"] == cf["message"]
PY
    # The report of the French grade: one language on the page.
    run "$shadelab" report --grade-json "$work/fr.json" --root "$project" --no-plots --lang fr -o "$work/report_fr"
    expect_rc 0
    python3 - "$work/report_fr/index.html" <<'PY' || fail "French report page"
import sys
html = open(sys.argv[1], encoding="utf-8").read()
assert '<html lang="fr"' in html, html[:200]
for text in ["rapport shadelab", "Bidon : mélange de textures et Phong par matériau", "vues échouent",
             ">échec<", "Cela ressemble à"]:
    assert text in html, text
for text in ["shadelab report", "What each technique does", ">fail<", "Looks like"]:
    assert text not in html, text
PY
    ;;
  bad_language_table)
    # A lab declaring both languages with a title missing one: exit 2 at its line, naming the fix.
    cp -r "$fixtures/root" "$work/root"
    python3 - "$work/root/labs/tiny/lab.toml" <<'PY'
import sys
p = sys.argv[1]
s = open(p, encoding="utf-8").read()
s = s.replace('title = "Tiny test lab"', 'lang = "fr"\nlanguages = ["fr", "en"]\ntitle = { fr = "Petit TP de test" }', 1)
open(p, "w", encoding="utf-8").write(s)
PY
    run "$shadelab" grade --root "$work/root" --submission "$work/root/student" --cache "$work/cache"
    expect_rc 2
    expect_text "lab.toml:6"
    expect_text "'title' in [lab] has no en text"
    expect_text 'title = { en = "…", fr = "…" }'
    # An unknown language code in a table is exit 2 at that line too.
    python3 - "$work/root/labs/tiny/lab.toml" <<'PY'
import sys
p = sys.argv[1]
s = open(p, encoding="utf-8").read()
s = s.replace('title = { fr = "Petit TP de test" }', 'title = { fr = "Petit TP de test", en = "Tiny", de = "Klein" }', 1)
open(p, "w", encoding="utf-8").write(s)
PY
    run "$shadelab" grade --root "$work/root" --submission "$work/root/student" --cache "$work/cache"
    expect_rc 2
    expect_text "lab.toml:6"
    expect_text "'de' in 'title' of [lab] is not a language code: use one of en, fr" ;;
  lang_option_values)
    run "$shadelab" grade --root "$fixtures/root" --submission "$fixtures/root/student" --lang de
    expect_rc 2; expect_text "--lang"
    run "$shadelab" report --grade-json "$work/none.json" --lang es -o "$work/r"
    expect_rc 2; expect_text "--lang" ;;
  *) fail "unknown case $case" ;;
esac
