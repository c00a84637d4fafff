<!-- expect: malformed XML: not well-formed -->
this is not a scene {"nodes": [1, 2, 3]} <<< >>>
