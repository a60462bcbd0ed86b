// What every page shares: the style sheet, the scripts, images embedded once as data: URIs,
// badges, notes and plots.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>

#include <unistd.h>

#include "html_text.hpp"
#include "pages.hpp"
#include "shadelab/image.hpp"

namespace shadelab::report {
namespace fs = std::filesystem;

namespace {

const char* page_css = R"CSS(
:root { --pass:#1f9d55; --warn:#d99a00; --fail:#d64545; --timeout:#7b4bc4; --crash:#111111;
  --skip:#8a8f98; --ink:#1d2330; --muted:#5d6675; --line:#e2e5ea; --paper:#ffffff;
  --bg:#f3f4f7; --dark:#1c1e24; }
* { box-sizing: border-box; }
body { margin:0; background:var(--bg); color:var(--ink);
  font:15px/1.5 system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif; }
main { max-width:1180px; margin:0 auto; padding:0 20px 60px; }
a { color:#2557c7; text-decoration:none; } a:hover { text-decoration:underline; }
header.top { background:var(--dark); color:#f2f3f5; padding:22px 0 18px; margin-bottom:22px; }
header.top .inner { max-width:1180px; margin:0 auto; padding:0 20px; display:flex; gap:28px;
  align-items:center; flex-wrap:wrap; }
header.top h1 { font-size:24px; margin:0; font-weight:650; letter-spacing:.2px; }
header.top .sub { color:#aab0bb; font-size:13px; }
.score { margin-left:auto; text-align:right; }
.score .big { font-size:34px; font-weight:700; font-variant-numeric:tabular-nums; }
.score .big small { font-size:18px; color:#aab0bb; font-weight:500; }
.meter { width:220px; height:8px; background:#3a3e48; border-radius:4px; overflow:hidden; margin-top:4px; }
.meter i { display:block; height:100%; background:var(--pass); }
.chips { display:flex; gap:6px; flex-wrap:wrap; margin-top:6px; }
.badge { display:inline-block; padding:1px 9px; border-radius:10px; color:#fff; font-size:12px;
  font-weight:650; text-transform:uppercase; letter-spacing:.4px; vertical-align:middle; }
.badge.pass { background:var(--pass); } .badge.warn { background:var(--warn); }
.badge.fail { background:var(--fail); } .badge.timeout { background:var(--timeout); }
.badge.crash { background:var(--crash); } .badge.skip { background:var(--skip); }
.notes { background:#fff7e0; border:1px solid #f0d68a; border-radius:8px; padding:10px 16px; margin:0 0 18px; }
.notes p { margin:4px 0; }
section.lab { margin-top:34px; }
h2 { font-size:21px; margin:0 0 12px; padding-bottom:6px; border-bottom:2px solid var(--line);
  display:flex; align-items:baseline; gap:12px; }
h2 .exercise { color:var(--muted); font-size:14px; font-weight:500;
  font-family:ui-monospace, "DejaVu Sans Mono", monospace; }
h2 .pts { margin-left:auto; font-size:16px; color:var(--muted); font-variant-numeric:tabular-nums; }
h3 { font-size:17px; margin:22px 0 10px; }
.card { background:var(--paper); border:1px solid var(--line); border-radius:10px; padding:14px 18px;
  margin:12px 0; box-shadow:0 1px 2px rgba(0,0,0,.04); }
.card.check { border-left:6px solid var(--skip); }
.card.check.pass { border-left-color:var(--pass); } .card.check.warn { border-left-color:var(--warn); }
.card.check.fail { border-left-color:var(--fail); } .card.check.timeout { border-left-color:var(--timeout); }
.card.check.crash { border-left-color:var(--crash); }
.check-head { display:flex; gap:10px; align-items:baseline; flex-wrap:wrap; }
.check-head .name { font-weight:650; font-size:16px; }
.check-head .exercise { color:var(--muted); font-family:ui-monospace, "DejaVu Sans Mono", monospace; font-size:13px; }
.check-head .pts { margin-left:auto; font-variant-numeric:tabular-nums; font-weight:600; }
.tag { font-size:11px; border:1px solid var(--line); border-radius:4px; padding:0 5px; color:var(--muted); }
.message { margin:6px 0 4px; }
table.summary { border-collapse:collapse; width:100%; background:var(--paper); border:1px solid var(--line);
  border-radius:10px; overflow:hidden; }
table.summary th, table.summary td { padding:6px 10px; border-bottom:1px solid var(--line); text-align:left; }
table.summary th { background:#fafbfc; font-size:13px; color:var(--muted); font-weight:600; }
table.summary td.num { text-align:right; font-variant-numeric:tabular-nums; white-space:nowrap; }
table.grid td.cell { text-align:center; font-variant-numeric:tabular-nums; }
td.cell.pass { background:#e3f4ea; } td.cell.warn { background:#fcf1d4; } td.cell.fail { background:#fbe2e2; }
td.cell.timeout { background:#ece3f8; } td.cell.crash { background:#d6d6d6; } td.cell.skip { background:#f0f0f0; }
.dark { background:var(--dark); border-radius:10px; padding:14px; }
.progression { display:flex; flex-wrap:wrap; align-items:flex-start; gap:8px 6px; }
.progression .arrow { color:#7d8493; font-size:22px; align-self:center; }
figure { margin:0; text-align:center; }
figure img { display:block; margin:0 auto; border-radius:4px; image-rendering:pixelated; background:#000; }
figure figcaption { color:#d7dae0; font-size:12.5px; margin-top:6px; max-width:256px; }
.plots { display:flex; flex-wrap:wrap; gap:14px; }
.plots figure { background:#fff; border:1px solid var(--line); border-radius:10px; padding:8px; }
.plots figure img { image-rendering:auto; background:#fff; max-width:100%; height:auto; }
.plots figure figcaption { color:var(--muted); }
.view { display:grid; grid-template-columns:auto 1fr; gap:16px; align-items:start; padding:12px 0;
  border-top:1px solid var(--line); }
.view:first-child { border-top:none; }
.view .triptych { display:flex; gap:10px; }
.view h4 { margin:0 0 6px; font-size:14px; display:flex; gap:8px; align-items:center; }
.view .vmsg { color:var(--muted); font-size:13px; margin:2px 0 8px; }
table.metrics { border-collapse:collapse; font-size:13px; font-variant-numeric:tabular-nums; }
table.metrics td { padding:2px 10px 2px 0; } table.metrics td:first-child { color:var(--muted); }
.missing { width:160px; height:160px; display:flex; align-items:center; justify-content:center;
  color:#9aa0aa; font-size:12px; border:1px dashed #555; border-radius:4px; padding:8px; }
.plots .missing { color:var(--muted); width:360px; height:120px; border-color:var(--line); }
details > summary { cursor:pointer; color:var(--muted); font-size:13px; margin-top:6px; }
pre.diag { background:#1c1e24; color:#eceff4; padding:10px 12px; border-radius:6px; overflow-x:auto;
  font:12.5px/1.45 ui-monospace, "DejaVu Sans Mono", monospace; margin:8px 0; }
pre.diag .loc { color:#ffb86c; } pre.diag .err { color:#ff6b6b; font-weight:bold; }
pre.diag .ln { color:#6b7280; } pre.diag .hit { background:#4a2327; display:inline-block; width:100%; }
nav.toc { display:flex; flex-wrap:wrap; gap:8px 18px; margin:0 0 6px; }
#class-table .scroll { overflow-x:auto; border:1px solid var(--line); border-radius:10px; }
#class-table table.grid { border:none; border-radius:0; width:auto; min-width:100%; overflow:visible; }
#class-table .hint { color:var(--muted); font-size:12px; font-weight:400; }
table.grid th[data-col] { cursor:pointer; white-space:nowrap; }
table.grid th[data-dir="asc"]::after { content:" ▲"; } table.grid th[data-dir="desc"]::after { content:" ▼"; }
table.grid th.lab { text-align:left; color:var(--ink); border-left:2px solid var(--line); }
table.grid th.lab span { position:sticky; left:140px; }  /* the lab's name stays readable while its checks scroll */
table.grid .first { border-left:2px solid var(--line); }
table.grid .name, table.grid .total { position:sticky; background:var(--paper); z-index:1; white-space:nowrap; }
table.grid th.name, table.grid th.total { background:#fafbfc; z-index:2; }
table.grid .name { left:0; box-shadow:inset -1px 0 var(--line); }
table.grid .total { right:0; box-shadow:inset 1px 0 var(--line); text-align:right; }
td.cell .badge { font-size:10.5px; padding:0 6px; white-space:nowrap; }
img.zoom { cursor:zoom-in; }
.zoomed { position:fixed; inset:0; background:rgba(10,11,14,.88); z-index:10; display:flex;
  flex-direction:column; align-items:center; justify-content:center; gap:8px; color:#d7dae0; cursor:zoom-out; }
.zoomed[hidden] { display:none; }
.zoomed img { image-rendering:pixelated; max-width:95vw; object-fit:contain; }
.compare-button { font:inherit; font-size:12.5px; margin:2px 0 8px; padding:2px 10px; border:1px solid var(--line);
  border-radius:6px; background:#fff; cursor:pointer; }
.compare { margin:6px 0 10px; display:flex; flex-direction:column; gap:6px; font-size:13px; color:var(--muted); }
.compare .stack { position:relative; width:384px; height:384px; padding:0; }
.compare .stack img { position:absolute; inset:0; width:384px; height:384px; image-rendering:pixelated; }
.compare input[type=range] { width:240px; vertical-align:middle; }
pre.diff { margin:8px 0 2px; padding:6px 10px; background:var(--paper); border:1px solid var(--line);
  overflow-x:auto; font-size:13px; } pre.diff del { color:#b42318; text-decoration:none; }
pre.diff ins { color:#067647; text-decoration:none; }
footer { color:var(--muted); font-size:12px; margin-top:40px; text-align:center; }
)CSS";

// Sets data-images-decoded / data-images-total on <body> once loaded: the tests read them from
// headless Chromium's DOM. The page needs no script to be read.
const char* decode_probe_script =
    "<script>window.addEventListener('load',function(){var im=document.images,n=0;"
    "for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)n++;}"
    "document.body.dataset.imagesDecoded=n;document.body.dataset.imagesTotal=im.length;});</script>";

// A FLIP heat map with each channel rounded to 16 levels: its low-error noise made it the page's
// heaviest image (~17 KB at 160 px, ~9 KB so), and it shows where the error is, not its 8th bit.
bool read_posterized(const fs::path& path, std::string& bytes) {
  try {
    Image image = read_image(path);
    for (float& v : image.pixels) v = std::round(std::clamp(v, 0.0f, 1.0f) * 15.0f) / 15.0f;
    const fs::path temp = fs::temp_directory_path() / fmt::format("shadelab-heat{}-{:x}.png", getpid(),
                                                                  std::hash<std::string>{}(path.string()));
    write_image(temp, image);
    const bool ok = read_file(temp, bytes);
    std::error_code error;
    fs::remove(temp, error);
    return ok;
  } catch (const std::exception&) {
    return read_file(path, bytes);
  }
}


// Runs at the end of the body, so repeated images get their src before the load event. Click on
// a render: full size over the page. "compare": the submission over the reference, a slider
// sets where one ends, "flicker" swaps them twice a second (differences blink).
const char* page_script = R"JS(<script>
(function(){
  document.querySelectorAll('img[data-same]').forEach(function(im){
    im.src=document.getElementById(im.dataset.same).src;});
  var overlay=document.createElement('div'); overlay.className='zoomed'; overlay.hidden=true;
  overlay.addEventListener('click',function(){overlay.hidden=true; overlay.innerHTML='';});
  document.body.appendChild(overlay);
  document.addEventListener('click',function(e){
    var t=e.target;
    if(t.tagName==='IMG'&&t.classList.contains('zoom')&&!t.closest('.compare')){
      var big=new Image(); big.src=t.src; big.alt=t.alt;
      big.style.height='min(90vh,'+Math.max(t.naturalHeight,512)+'px)';
      var cap=document.createElement('div'); cap.textContent=t.alt+' ('+t.naturalWidth+'×'+t.naturalHeight+' px, click to close)';
      overlay.append(big,cap); overlay.hidden=false;
    }
    if(t.classList.contains('compare-button')){
      var view=t.closest('.view'), old=view.querySelector('.compare');
      if(old){old.remove(); return;}
      var sub=view.querySelector('img[data-role=submission]'), ref=view.querySelector('img[data-role=reference]');
      var box=document.createElement('div'); box.className='compare';
      box.innerHTML='<div class="stack dark"></div>'+
        '<label>reference ◀ <input type="range" min="0" max="100" value="50"> ▶ submission</label>'+
        '<label><input type="checkbox" class="flicker"> flicker</label>';
      var r=new Image(), s=new Image(), range=box.querySelector('input[type=range]');
      box.firstChild.append(r,s);
      r.src=ref.src; s.src=sub.src; r.alt=ref.alt; s.alt=sub.alt;
      function cut(){s.style.clipPath='inset(0 0 0 '+range.value+'%)';}
      range.addEventListener('input',cut); cut();
      var timer=null;
      box.querySelector('.flicker').addEventListener('change',function(e){
        clearInterval(timer); s.style.visibility='';
        if(e.target.checked){s.style.clipPath='none'; var on=true;
          timer=setInterval(function(){on=!on; s.style.visibility=on?'':'hidden';},500);}
        else cut();});
      t.after(box);
    }
  });
  // "#compare-first" / "#zoom-first" in the URL open the first comparison / enlargement (a link
  // can show a student a comparison; the tests check both in headless Chromium).
  window.addEventListener('load',function(){
    var pick={'#compare-first':'.compare-button','#zoom-first':'img.zoom'}[location.hash];
    var el=pick&&document.querySelector(pick); if(el) el.click();
  });
})();
</script>)JS";


}  // namespace

std::string status_class(Status status) { return to_string(status); }

std::string badge(Status status, Lang lang) {
  return fmt::format("<span class=\"badge {}\">{}</span>", status_class(status), escape_markup(status_text(status, lang)));
}

void Page::image(const fs::path& path, const std::string& alt, int display_width, const std::string& role) {
  std::string bytes;
  if (path.empty() || !(role == "heatmap" ? read_posterized(path, bytes) : read_file(path, bytes))) {
    html += fmt::format("<div class=\"missing\">{}</div>",
                        escape_markup(path.empty() ? "not rendered" : "missing: " + path.filename().string()));
    return;
  }
  int width = 0, height = 0;
  std::string attributes;
  if (png_size(bytes, width, height)) {
    // Small renders are shown enlarged with crisp pixels; plots at their own size.
    int shown_width = display_width > 0 ? display_width : width;
    int shown_height = int(std::lround(double(height) * shown_width / width));
    attributes = fmt::format(" width=\"{}\" height=\"{}\"", shown_width, shown_height);
  }
  if (!role.empty()) attributes += fmt::format(" data-role=\"{}\"", role);
  if (display_width > 0) attributes += " class=\"zoom\"";
  const std::string key = fmt::format("{:016x}-{}", fnv1a(bytes), bytes.size());
  auto [seen, first] = embedded_.emplace(key, fmt::format("img{}", embedded_.size()));
  if (first)
    html += fmt::format("<img id=\"{}\" alt=\"{}\"{} src=\"data:image/png;base64,{}\">", seen->second,
                        escape_markup(alt), attributes, base64(bytes));
  else
    html += fmt::format("<img alt=\"{}\"{} data-same=\"{}\">", escape_markup(alt), attributes, seen->second);
  ++images;
}

void write_plots(Page& page, const std::vector<PlotRef>& plots, const std::string& id) {
  if (plots.empty()) return;
  page.html += fmt::format("<div class=\"plots\" id=\"{}\">", id);
  for (const auto& plot : plots) {
    page.html += "<figure>";
    // The plot carries its own title; a caption only names a plot that is missing.
    if (fs::exists(plot.png)) {
      page.image(plot.png, plot.caption);
    } else {
      page.html += "<div class=\"missing\">plot not drawn (see the note at the top)</div>";
      page.html += fmt::format("<figcaption>{}</figcaption>", escape_markup(plot.caption));
    }
    page.html += "</figure>";
  }
  page.html += "</div>";
}

void write_notes(Page& page, const std::vector<std::string>& notes) {
  if (notes.empty()) return;
  page.html += "<div class=\"notes\" id=\"notes\">";
  for (const auto& note : notes) page.html += "<p>" + escape_markup(note) + "</p>";
  page.html += "</div>";
}

std::vector<std::string> with_warnings(const Context& context) {
  std::vector<std::string> notes = context.warnings;
  notes.insert(notes.end(), context.notes.begin(), context.notes.end());
  return notes;
}

std::string page_start(const std::string& title, Lang lang) {
  return fmt::format("<!DOCTYPE html><html lang=\"{}\"><head><meta charset=\"utf-8\">"
                     "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
                     "<title>{}</title><style>{}</style>{}</head><body>",
                     lang_code(lang), escape_markup(title), page_css, decode_probe_script);
}

std::string page_end(const Context& context) {
  return fmt::format("<footer>{}</footer></main>{}</body></html>\n",
                     escape_markup(tr(context.lang, Msg::report_generated, context.generated_at)), page_script);
}


std::string now_text() {
  std::time_t t = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M", std::localtime(&t));
  return text;
}


}  // namespace shadelab::report
