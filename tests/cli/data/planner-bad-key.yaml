scenario: ../../../config/scenarios/merging.yaml
deadline_ms: 200
publish_margin: 10
