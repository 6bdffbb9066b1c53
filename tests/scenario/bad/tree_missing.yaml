# expect: 6: behaviour-tree file not found: `no_such_tree.xml`
track:
  closed: false
  path: [{straight: 2.0}]
agent:
  tree: no_such_tree.xml
