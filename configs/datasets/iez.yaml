# The paper's prototype walks: 14 public walks of the 22.1 m closed rectangle, two MPU-6050 in one
# box on a foot (raw counts, ranges from the file name). Every key of a dataset
# description: docs/usage/datasets.md.
name: iez
title: Real walks of the paper's prototype (two MPU-6050 on one foot)
origin: "GitHub repository pajaraca/IEZ, folder dataset/"
licence: none stated (the repository has no licence file)
citation: 'R. N. Rocha e Silva, G. E. Gonçalves, V. W. C. de Medeiros, "Avaliação de Unidade de Medição Inercial Utilizando Técnicas de Reconstrução de Trajetória de Pedestres"'
folder: iez
files: ["conf-*.csv"]
format: iez
imus: [1, 2]
rate: 100 # Hz, nominal (jittered integer-ms timestamps)
truth:
  kind: length
  source: the course's known length; the walk starts and ends at the same point
  closed_loop: true
  length_m: 22.1 # m
floor: flat
published:
  - metric: EP
    value: 0.00982
    method: 15IEZ+ZARU, C33, mean over 30 walks (the paper's best)
    source: the paper's Table III
  - metric: abs_ED
    value: 0.09566
    method: 15IEZ+ZARU, C33, mean over 30 walks
    source: the paper's Table IV
