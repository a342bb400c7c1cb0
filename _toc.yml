# Table of contents (sphinx-external-toc, format jb-book). Chapters are book/NN_name.md MyST
# notebooks; the glob picks up every numbered chapter in file-name order.
format: jb-book
root: book/intro
options:
  numbered: true
chapters:
  - glob: book/[0-9]*
  - file: book/references
