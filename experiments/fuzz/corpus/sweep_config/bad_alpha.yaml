datasets: [{kind: simulated}]
algorithms: [{id: 9IEZ}]
configurations: [C03]
statistics: {alpha: 1.5}
