# The documentation site: `make docs` builds it into site/ (offline, --strict).
# Pages live in docs/ (docs/design.md and docs/summary.md included as they are); the
# compression schemes and the command-line reference are generated at build time by
# docs/hooks.py; the API reference is read from the numpydoc docstrings (mkdocstrings).
site_name: dppla-bench
site_description: Optimal key postures (DPPLA targets) of motion trajectories, and the benchmark study around them
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: false

exclude_docs: |
  hooks.py
  __pycache__/

hooks:
  - docs/hooks.py

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

theme:
  name: material
  font: false            # no Google Fonts: the site builds and reads offline
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      primary: indigo

plugins:
  - search
  - autorefs
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            docstring_section_style: table
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_submodules: false
            members_order: source
            filters: ["!^_"]
            show_signature_annotations: false
            separate_signature: true
            merge_init_into_class: true
            show_if_no_docstring: false
            heading_level: 2

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - def_list
  - footnotes
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.inlinehilite
  - pymdownx.superfences

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - The method and its variants: method.md
  - The study's design and plan: study.md
  - Running the study: guide.md
  - The command line: command-line.md
  - Compression schemes: compression-schemes.md
  - Design notes (definitions): design.md
  - Measured results (summary): summary.md
  - Reference:
      - Command line: reference/cli.md
      - "dppla_bench (the top-level API)": reference/api.md
      - dppla_bench.keys: reference/keys.md
      - dppla_bench.methods: reference/methods.md
      - dppla_bench.signals: reference/signals.md
      - dppla_bench.data.gestures: reference/gestures.md
      - dppla_bench.compression: reference/compression.md
      - dppla_bench.study: reference/study.md
