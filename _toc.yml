# Table of contents (sphinx-external-toc, format jb-book). Chapters are book/NN_name.md MyST
# notebooks; the glob picks up every numbered chapter in file-name order.
format: jb-book
root: book/intro
options:
  numbered: true
chapters:
  - glob: book/[0-9]*
  - file: book/api/index
    sections:
      - file: book/api/dualarm.params
      - file: book/api/dualarm.arm
      - file: book/api/dualarm.closed_chain
      - file: book/api/dualarm.reduced
      - file: book/api/dualarm.plant
      - file: book/api/dualarm.scenario
      - file: book/api/dualarm.sliding1d
      - file: book/api/dualarm.vsc
      - file: book/api/dualarm.controllers
      - file: book/api/dualarm.simulate
      - file: book/api/dualarm.baselines
      - file: book/api/dualarm.bounds
      - file: book/api/dualarm.forceloop
      - file: book/api/dualarm.chattering
      - file: book/api/dualarm.montecarlo
      - file: book/api/dualarm.analysis
      - file: book/api/dualarm._jit
      - file: book/api/dualarm.checks
      - file: book/api/dualarm.views
      - file: book/api/dualarm.teaching
  - file: book/references
