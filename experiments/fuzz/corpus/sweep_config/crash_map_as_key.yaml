datasets:
  - kind: real
?    imus: /tl}]
configurations: Ÿ““ú