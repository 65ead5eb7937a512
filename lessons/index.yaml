# The lessons in the order the page lists them. Each is <id>.<language>.md in this folder
# (lessons/README.md describes the format); `languages` are those with lesson files.
lessons:
  - prologue
  - layers
  - lifting
  - manifoldness
  - riemann-hurwitz
  - cut-independence
  - sphere-covers
  - index-relation
  - riemann-surfaces
languages: [en]
