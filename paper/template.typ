// The manuscript's template (vendored: no package is downloaded at compile time).
//
// US letter, two columns of 3.4 in (the width the study's figures are drawn for),
// numbered sections, figure and table styling. Every number of the text comes
// from values.json through `v`: a missing key stops the build with the key's name.

// -- the values -------------------------------------------------------------------------
// values.json is found at the compile root (or where sys.inputs.values says).
#let values = json(sys.inputs.at("values", default: "/values.json"))

// The value at a dotted path ("claims.velocity.verdict"); integer parts index arrays.
// Panics, naming the key, when a part is absent or the value is null: the build fails
// instead of printing "none".
#let v(path) = {
  if type(path) != str {
    panic("v() takes a dotted key of values.json, not " + repr(path) + " (use std.v for spacing)")
  }
  let cur = values
  let seen = ()
  for part in path.split(".") {
    seen.push(part)
    if type(cur) == dictionary {
      if part not in cur {
        panic("values.json has no key `" + seen.join(".") + "` (asked for `" + path + "`)")
      }
      cur = cur.at(part)
    } else if type(cur) == array {
      let i = int(part)
      if i < 0 or i >= cur.len() {
        panic("values.json: `" + seen.join(".") + "` is out of range (asked for `" + path + "`)")
      }
      cur = cur.at(i)
    } else {
      panic("values.json: `" + seen.slice(0, -1).join(".") + "` is a value, not a table (asked for `" + path + "`)")
    }
    if cur == none {
      panic("values.json: `" + seen.join(".") + "` is null (asked for `" + path + "`)")
    }
  }
  cur
}

// Whether values.json has a (non-null) value at a dotted path: for the parts of the text
// that only some studies have (a figure of a recording, the sensitivity of a full run).
#let has(path) = {
  let cur = values
  for part in path.split(".") {
    if type(cur) != dictionary or part not in cur or cur.at(part) == none { return false }
    cur = cur.at(part)
  }
  true
}

// "yes" flags of values.json ("sensitivity.available").
#let available(section) = v(section + ".available") == "yes"

// The verdict words, coloured (text extraction still reads the word).
#let verdict-colours = (
  "reproduced": rgb("#1b7837"),
  "exceeded": rgb("#2166ac"),
  "inconclusive": rgb("#b35806"),
  "contradicted": rgb("#b2182b"),
  "n/a": rgb("#6b6b6b"),
)
#let verdict(word) = text(fill: verdict-colours.at(word, default: black), weight: "bold", word)

// A cell's text: its lines ("\n" in the generated table) as lines.
#let lines(s) = s.split("\n").join(linebreak())

// A unit's cell: "verdict at rate" over "value [interval]"; the verdict word coloured.
#let unit-cell(s) = {
  let parts = s.split("\n")
  let head = parts.at(0)
  let word = ("reproduced", "exceeded", "inconclusive", "contradicted", "n/a").find(x => head.starts-with(x))
  let first = if word == none { head } else {
    text(fill: verdict-colours.at(word), word) + head.slice(word.len())
  }
  (first, ..parts.slice(1)).join(linebreak())
}

// -- tables from the generated CSV files --------------------------------------------------
// The first row is the header; a row whose first cell starts with "== " is a group
// heading spanning the table. `columns` and `align` as in `table`; the cells of the
// columns in `unit-cols` are unit verdicts (coloured), of `claim-col` claim verdicts.
#let csv-table(path, columns: auto, align: auto, size: 7pt, unit-cols: (), claim-col: none) = {
  let rows = csv(path)
  if rows.len() < 1 { panic("table " + path + " is empty") }
  let head = rows.at(0)
  let n = head.len()
  let cells = ()
  for row in rows.slice(1) {
    if row.at(0).starts-with("== ") {
      cells.push(table.cell(colspan: n, inset: (top: 4pt, bottom: 2pt, x: 3pt),
        emph(row.at(0).slice(3))))
    } else {
      for (i, c) in row.enumerate() {
        if i in unit-cols { cells.push(unit-cell(c)) }
        else if i == claim-col { cells.push(verdict(c)) }
        else { cells.push(lines(c)) }
      }
    }
  }
  set text(size: size)
  set par(justify: false, leading: 0.4em)
  // names of methods and units may break after an underscore
  show "_": "_" + sym.zws
  table(
    columns: if columns == auto { n } else { columns },
    align: if align == auto { left } else { align },
    stroke: none,
    inset: (x: 2.5pt, y: 2.2pt),
    table.hline(stroke: 0.7pt),
    table.header(..head.map(h => text(weight: "bold", lines(h)))),
    table.hline(stroke: 0.4pt),
    ..cells,
    table.hline(stroke: 0.7pt),
  )
}

// A figure of the study: its image (SVG or PNG) at its natural (print) size, shrunk to
// the column's or the page's width when wider (`wide` figures span both columns); the
// caption says what is shown and with which uncertainty.
#let text-width = 8.5in - 2 * 0.75in
#let column-gutter = 0.2in
#let column-width = (text-width - column-gutter) / 2
// the tallest a figure may be drawn (its caption must fit beside it on an empty column)
#let figure-max-height = 7in

#let study-figure(key, caption, wide: auto, width: auto, placement: auto) = {
  let f = v("figures." + key)
  let path = v("figures." + key + ".path")
  let w = float(v("figures." + key + ".width_pt")) * 1pt
  let h = float(v("figures." + key + ".height_pt")) * 1pt
  let is-wide = if wide == auto { f.wide == "yes" } else { wide }
  let room = if is-wide { text-width } else { column-width }
  let drawn = if width == auto { calc.min(w, room, figure-max-height * (w / h)) } else { width }
  figure(
    image(path, width: drawn),
    caption: caption,
    placement: if placement != auto { placement } else if is-wide { top } else { auto },
    scope: if is-wide and placement == auto { "parent" } else { "column" },
  )
}

// Two column-wide figures side by side, in one float across the page (a tall figure
// alone in a column can find no room below a page-wide one). Each is (key, caption,
// label name).
#let figure-pair(a, b) = place(top, float: true, scope: "parent", clearance: 1.2em,
  grid(columns: (1fr, 1fr), column-gutter: column-gutter, align: top,
    ..(a, b).map(((key, caption, name)) => [#study-figure(key, caption, wide: false,
      placement: none)#label(name)])))

// -- the page ---------------------------------------------------------------------------
#let paper(title: "", subtitle: "", authors: "", abstract: [], keywords: (), body) = {
  set document(title: title, author: authors)
  set page(
    paper: "us-letter",
    margin: (x: (8.5in - text-width) / 2, top: 0.8in, bottom: 0.8in),
    columns: 2,
    numbering: "1",
    number-align: center,
    header: context {
      if counter(page).get().first() > 1 {
        set text(size: 7.5pt, fill: luma(90))
        [#title #h(1fr) #authors]
        std.v(-4pt)
        line(length: 100%, stroke: 0.3pt + luma(150))
      }
    },
  )
  set columns(gutter: column-gutter)
  set text(font: "Libertinus Serif", size: 9.5pt, lang: "en", hyphenate: false)
  set par(justify: true, leading: 0.55em, spacing: 0.75em, first-line-indent: 0pt)
  show math.equation: set text(font: "New Computer Modern Math")
  show raw: set text(font: "DejaVu Sans Mono", size: 0.85em)

  set heading(numbering: "1.1")
  show heading.where(level: 1): it => {
    set text(size: 10.5pt, weight: "bold")
    block(above: 1.2em, below: 0.6em, it)
  }
  show heading.where(level: 2): it => {
    set text(size: 9.5pt, weight: "bold", style: "italic")
    block(above: 1em, below: 0.5em, it)
  }

  set figure(gap: 0.6em)
  show figure: set block(breakable: false)
  show figure.where(kind: table): set figure.caption(position: top)
  set figure.caption(separator: [. ])
  show figure.caption: it => {
    set text(size: 8pt)
    set par(justify: true, leading: 0.45em)
    block(width: 100%, sticky: true, align(left, [#text(weight: "bold")[#it.supplement #context it.counter.display(it.numbering)]#it.separator#it.body]))
  }
  show ref: set text(fill: rgb("#1f3a73"))
  // the study's tables write symbols in plain text: typeset them
  show "V_Tg": [$V_"Tg"$]
  show "K_Tg": [$K_"Tg"$]
  show "A_Tg": [$A_"Tg"$]
  show "P_Tg": [$P_"Tg"$]
  show "v kappa": [$v kappa$]
  show ">=": sym.gt.eq
  // intervals and ranges are read as one: never broken across lines
  show regex("\[[-+]?\d+\.\d+, [-+]?\d+\.\d+\]"): box
  show regex("[-+]?\d+\.\d+ to [-+]?\d+\.\d+"): box

  show link: set text(fill: rgb("#1f3a73"))

  // the title block, across both columns
  place(top + center, float: true, scope: "parent", clearance: 1.6em, {
    set par(justify: false)
    align(center, {
      text(size: 16pt, weight: "bold", title)
      if subtitle != "" { linebreak(); std.v(0.15em); text(size: 11pt, style: "italic", subtitle) }
      std.v(0.6em)
      text(size: 10pt, authors)
    })
    std.v(0.6em)
    block(width: 100%, inset: (x: 0.4in), {
      set align(left)
      set text(size: 9pt)
      set par(justify: true)
      [*Abstract.* ]
      abstract
      if keywords.len() > 0 {
        std.v(0.3em)
        [*Keywords:* #keywords.join(", ")]
      }
    })
    std.v(0.2em)
    line(length: 100%, stroke: 0.4pt + luma(120))
  })
  body
}
