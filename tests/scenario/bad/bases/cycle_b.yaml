# The other half of extends_cycle.yaml's cycle.
extends: ../extends_cycle.yaml
