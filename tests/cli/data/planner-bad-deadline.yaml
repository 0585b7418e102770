deadline_ms: 5
