datasets:
  - kind: real
    path: /tmp
    imus: [2]
    true_length: 22.1
  - kind: emulated
    path: /
algorithms: [{id: 9IEZ+MAD, parameters: {madgwick.beta: 0.1, alignment.samples: 150}}]
configurations: all
