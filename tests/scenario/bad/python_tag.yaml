# expect: 2: unsupported YAML tag
track: !!python/object/apply:os.system {args: [echo hi]}
