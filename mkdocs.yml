# The documentation site: `mkdocs build --strict` (the `docs` extra). Half of it is generated at
# build time from the code and the committed results by docs/hooks.py.
site_name: udssc-bench
site_description: Mixed-autonomy traffic control from pixels, on SUMO, as PettingZoo envs.
docs_dir: docs
site_dir: site
# file:// pages (and the Chromium test) need links to .html files, not folders
use_directory_urls: false
exclude_docs: |
  hooks.py
  griffe_roles.py
hooks:
  - docs/hooks.py
theme:
  name: material
  font: false  # no request to a font server
  features:
    - navigation.sections
    - content.code.copy
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            extensions:
              - docs/griffe_roles.py:ReSTRoles
            docstring_style: null
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            filters: ["!^_"]
            heading_level: 2
markdown_extensions:
  - tables
  - admonition
  - attr_list
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
validation:
  omitted_files: info  # tables linked from their folder's page, not listed in the nav
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Guides:
      - guides/python.md
      - guides/libraries.md
      - guides/training.md
      - guides/scoring.md
      - guides/safety.md
      - guides/robustness.md
      - guides/headroom.md
      - guides/speed.md
      - guides/faults.md
      - guides/replay.md
      - guides/cli.md
  - development.md
