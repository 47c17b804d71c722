filter: {type: "ho\ncbf", "ep\x1b[31msilon": 1}
"line\nbreak": 2
