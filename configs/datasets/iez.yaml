# The paper's prototype walks: 14 public walks of the 22.1 m closed rectangle, two MPU-6050 in one
# box on a foot (raw counts, ranges from the file name). Every key of a dataset
# description: docs/usage/datasets.md.
name: iez
title: Real walks of the paper's prototype (two MPU-6050 on one foot)
origin: "GitHub repository pajaraca/IEZ, folder dataset/"
url: https://github.com/pajaraca/IEZ/tree/30b06d5473973a3831e7d2d8af453ecc7f396fe3/dataset  # the commit whose files the checksums below list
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
checksums:  # bytes and SHA-256 by pdrbench datasets --checksums iez
  - {file: conf-0000-coleta01-02-06-21-5ds_01.csv, bytes: 227448, sha256: c1d2d7bfe4fbe0ee9560185e120586db76f7a1b2477d7d158fd74372a52e2a46}
  - {file: conf-0101-coleta03-10-06-21-11ds_12.csv, bytes: 222360, sha256: 70006ef1593bb421a4dbe1634ec8ef1703e938254b9b05669181f1c1a63dc00d}
  - {file: conf-0202-coleta04-22-06-21-10ds_04.csv, bytes: 219706, sha256: 7a69a3d164cddf9e9edba93828d9d3739f5171b6bfd1068d4704a1d94aae5726}
  - {file: conf-0303-coleta07-22-06-21-10ds_06.csv, bytes: 199939, sha256: 83e5407f03850a17c7931eb521abb96c0d72895c230e969704bc68d23df6b730}
  - {file: conf-1010-coleta01-25-06-21-10ds_09.csv, bytes: 206123, sha256: fad9426230881898b0bdef411182e163845b5453ff6ae18643ab42d75c145d01}
  - {file: conf-1111-coleta03-14-06-21-10ds_03.csv, bytes: 206350, sha256: 75d4f085040046b4cc43c2cd57e7a551e823d38d90d6901890f0f169d73ed829}
  - {file: conf-1313-coleta07-25-06-21-10ds_04.csv, bytes: 189431, sha256: fdf7fdd1b5a4a6a1f665e19d941e753ed5f0fa82a4ffa4b399574a5c3a4777d9}
  - {file: conf-2020-coleta10-25-06-21-10ds_10.csv, bytes: 198043, sha256: 25aabf0111c8332080a14365d94036b6c2826c625990444743af41801d373874}
  - {file: conf-2222-coleta02-22-06-21-10ds_05.csv, bytes: 213682, sha256: 010a3950d62897ae57b2d9e548b33ccceef524f2113122ea10afd020de9aead1}
  - {file: conf-2323-coleta02-29-06-21-12ds_11.csv, bytes: 187757, sha256: c5d29b7e2f14f9c5bd06cc91beaa6c80227ab94ab91ee144b4b0b2d8d4662003}
  - {file: conf-3030-coleta06-29-06-21-10ds_06.csv, bytes: 197570, sha256: 0144bff10fe0b3e12d03caa5e61279638eb4416a1092da4b2a40ae04da685a53}
  - {file: conf-3131-coleta09-29-06-21-10ds_06.csv, bytes: 197183, sha256: 8fa30eb89d22677e2873ca0c90957da91ef25e35af99e5dd39aad70a680e5352}
  - {file: conf-3232-coleta12-29-06-21-11ds_03.csv, bytes: 200430, sha256: 4a3db73b6d33d2db243f5a8e49c4377e132245e773c8142b88481504b8d03713}
  - {file: conf-3333-coleta04-02-06-21-5ds_03.csv, bytes: 213452, sha256: 68f6afdabc8057643116219eacbea09fd17397a2510fda81e42006e17c0697c0}
