# A Sphinx project with a stereoflight instance in a page. Copy the stereoflight package folder
# to _static/stereoflight/ (Sphinx copies html_static_path into the built site's _static/),
# then `sphinx-build -b html . _build/html` and serve _build/html over http.
project = "Flying through the vertical"
copyright = "2026, the course's authors"
html_static_path = ["_static"]
# No extension is needed: the page uses the raw directive.
extensions = []
