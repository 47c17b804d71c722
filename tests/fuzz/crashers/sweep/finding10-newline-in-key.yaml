base: x.yaml
"a\nb": 1
grid: {"c\rd": [1]}
