# The documentation site: `.venv/bin/mkdocs serve` (or `build`), from docs/.
# tests/test_docs_site.py builds it with --strict and checks that every page is in the nav.
site_name: sumo-platoon
site_description: Fuel-economical truck platooning in SUMO
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  font: false  # the system's fonts: the site loads nothing from elsewhere
  features:
    - navigation.sections
    - navigation.top
    - search.suggest
    - content.code.copy
  palette:
    scheme: default

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: ["."]
          options:
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            members_order: source
            merge_init_into_class: true
            show_signature_annotations: true
            separate_signature: true

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
      # GitHub's anchors, so that the links between pages work on GitHub and on the site.
      slugify: !!python/object/apply:pymdownx.slugs.slugify {kwds: {case: lower}}
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - How-to guides:
      - Your own network: networks.md
      - Your own controller (Python API): api.md
      - Fleets of trucks: fleets.md
      - Sweeps, locally or on a cluster: sweeps.md
      - Reproduce the paper: reproducing.md
  - Reference:
      - Strategies and scenarios: strategies.md
      - Run options and inputs: inputs.md
      - Outputs and events: outputs.md
      - Parameters: parameters.md
      - Performance: performance.md
      - API reference:
          - platoon_traci: reference/platoon_traci.md
          - controllers: reference/controllers.md
          - platoon_sweep: reference/platoon_sweep.md
  - Studies:
      - Overview: studies.md
      - The paper's results: results.md
      - Motorway traffic: motorway.md
      - Hills: hills.md
      - Safety on real roads: safety.md
      - Knowledge like a real truck's: predictors.md
      - Faults: faults.md
      - Robustness: robustness.md
      - Winning in traffic (eco-traffic): traffic.md
      - Fleets on the corridor: corridor.md
      - Signals ahead (SPaT): signals.md
  - Design choices: choices.md
  - Project:
      - Contributing: contributing.md
      - Changelog: changelog.md
      - License: license.md
