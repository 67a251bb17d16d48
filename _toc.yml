# Table of contents: the chapters follow the lecture's order.
format: jb-book
root: book/intro
parts:
  - caption: Appendices
    chapters:
      - file: book/conventions
      - file: book/bibliography
