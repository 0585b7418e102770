scenario: misspelt
sampling_tme: 0.2
horizon: 15
