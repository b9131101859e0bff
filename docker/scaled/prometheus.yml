# Prometheus scraping the three replicas of compose.scaled.yaml every 5 s.
global:
  scrape_interval: 5s
scrape_configs:
  - job_name: ralign
    static_configs:
      - targets: ["ralign-1:9464", "ralign-2:9464", "ralign-3:9464"]
