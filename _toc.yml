format: jb-book
root: book/intro
parts:
  - caption: "Lab report: identification"
    numbered: true
    chapters:
      - file: book/01_pendulum
      - file: book/02_servo
      - file: book/03_full_plant
  - caption: "Lab report: control"
    numbered: true
    chapters:
      - file: book/04_limits
      - file: book/05_control
  - caption: "Thesis: the cart-pole"
    numbered: true
    chapters:
      - file: book/06_cartpole_model
      - file: book/07_cartpole_pid
  - caption: "Thesis: fractional calculus and control"
    numbered: true
    chapters:
      - file: book/08_fractional_calculus
      - file: book/09_fractional_systems
      - file: book/10_fopid_vs_pid
  - caption: "Back matter"
    chapters:
      - file: book/errata
      - file: book/glossary
      - file: book/appendix_reproducibility
      - file: book/appendix_benchmarks
      - file: book/data
      - file: book/references
