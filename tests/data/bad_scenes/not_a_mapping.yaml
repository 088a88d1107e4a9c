# expect: 2 a scene file must be a YAML mapping
- just
- a list
