// The report's pages and what they share. Each page is one self-contained file (images as
// data: URIs, inline CSS) so it can be mailed or uploaded to a course site and opened from
// file:// without a server. Pages read the typed grade result (shadelab/results.hpp).
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "plots.hpp"
#include "shadelab/report.hpp"
#include "shadelab/results.hpp"

namespace shadelab::report {

// One page's text, with data: URIs for its images. An image whose bytes are already on the page
// (the reference of a view shared by several checks, the black heat map of a passing view) is
// embedded once; its repeats copy the first one's src (page_script), which keeps pages small.
class Page {
public:
  std::string html;
  int images = 0;

  // `role` "heatmap" posterizes the image (16 levels a channel); "submission"/"reference" mark the
  // pair the compare button overlays. `display_width` > 0 shows it at that width, zoomable.
  void image(const std::filesystem::path& path, const std::string& alt, int display_width = 0,
             const std::string& role = {});

private:
  std::map<std::string, std::string> embedded_;  // bytes' hash -> id of the <img> holding them
};

struct PlotRef {
  std::filesystem::path png;
  std::string caption;
};

struct Context {
  std::vector<std::string> notes;
  std::vector<std::string> warnings;  // the class page's (or the only page's) extra notes
  std::string generated_at;
  std::string index_sections;  // the index page's last sections (the mutation summary); empty elsewhere
  Lang lang = Lang::en;        // of every student-facing page (ReportOptions::lang); one language per page
};

// A status as the page's CSS class, and as a coloured badge.
std::string status_class(Status status);
std::string badge(Status status, Lang lang);
std::string page_start(const std::string& title, Lang lang);
std::string page_end(const Context& context);
void write_notes(Page& page, const std::vector<std::string>& notes);
void write_plots(Page& page, const std::vector<PlotRef>& plots, const std::string& id);
std::vector<std::string> with_warnings(const Context& context);
std::string now_text();
inline double share(double points, double max_points) { return max_points > 0 ? points / max_points : 0.0; }

struct SubmissionPlots {
  std::map<std::string, std::vector<PlotRef>> per_lab;  // lab name -> plots
};
SubmissionPlots plan_submission_plots(const SubmissionResult& submission, PlotSet& plots, Lang lang);
std::string submission_page(const SubmissionResult& submission, const SubmissionPlots& plots, const Context& context,
                            const std::string& back_link);

std::vector<PlotRef> plan_class_plots(const std::vector<SubmissionResult>& submissions, PlotSet& plots, Lang lang);
std::string class_page(const std::vector<SubmissionResult>& submissions, const std::vector<std::string>& page_names,
                       const std::vector<PlotRef>& plots, const Context& context);

// The instructor's page of `shadelab mutate` results (mutation_section.cpp): it quotes lines of
// the reference.
std::string mutation_page(const std::vector<nlohmann::json>& runs, const Context& context);

}  // namespace shadelab::report
