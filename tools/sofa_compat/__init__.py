"""tools/sofa-compatibility.py's parts: scenes, running, messages, families, counts, report."""
