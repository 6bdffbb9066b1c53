# expect: 2: `extends`: no such file `bases/nowhere.yaml`
extends: bases/nowhere.yaml
name: orphan
