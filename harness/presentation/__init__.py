"""How results are shown: the figures (matplotlib, without pyplot), the tables as Markdown and HTML, the chart pages."""
