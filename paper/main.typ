// The reproduction paper. Every number and verdict word comes from values.json
// (written by dppla_bench.study.reporting.paper from the study's tables) through `v`; the tables
// are the generated CSV files under /tables, the figures the study's SVG files under
// /figures. Build: `make paper` (the workflow's rule build_paper).
#import "template.typ": *

#show: paper.with(
  title: v("meta.title"),
  subtitle: v("meta.subtitle"),
  authors: v("meta.authors"),
  abstract: include "sections/abstract.typ",
  keywords: ("motion capture", "polygonal approximation", "dynamic programming", "kinematics",
    "reproducibility"),
)

#include "sections/introduction.typ"
#include "sections/methods.typ"
#include "sections/results.typ"
#include "sections/compression.typ"
#include "sections/applications.typ"
#include "sections/limitations.typ"
#include "sections/reproducibility.typ"

#bibliography("refs.bib", title: "References", style: "ieee")
