# The docs as contracts (docs/design.md "Docs"): every Python and shell snippet of README.md and
# docs/ runs on the built casadyn and the installed package; relative links point to files.
casadyn_add_pytest(docs_snippets ${CMAKE_CURRENT_SOURCE_DIR}/test_docs_snippets.py TIMEOUT 900)
